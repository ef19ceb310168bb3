#pragma once

// Private to the experiments module: the small pieces every experiment uses to write its outputs.

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <system_error>

#include "vsnav/error.hpp"

namespace vsnav::experiments::detail {

/// Creates `dir` (and its parents); throws InputError naming it when that fails.
inline void ensure_directory(const std::filesystem::path& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error || !std::filesystem::is_directory(dir)) {
    throw InputError("cannot create output directory '" + dir.string() + "': " + error.message());
  }
}

/// A file opened for writing; throws InputError naming the path when it cannot be.
inline std::ofstream open_for_writing(const std::filesystem::path& path) {
  std::ofstream stream(path);
  if (!stream) {
    throw InputError("cannot write '" + path.string() + "'");
  }
  stream.precision(10);
  return stream;
}

inline void write_json(const std::filesystem::path& path, const nlohmann::json& value) {
  std::ofstream stream = open_for_writing(path);
  stream << value.dump(2) << "\n";
}

/// One CSV row of numbers.
inline void write_row(std::ofstream& stream, std::initializer_list<double> values) {
  bool first = true;
  for (const double value : values) {
    stream << (first ? "" : ",") << value;
    first = false;
  }
  stream << "\n";
}

}  // namespace vsnav::experiments::detail
