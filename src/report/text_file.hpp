#pragma once
// Private to the report module: how its writers put a whole text file on disk.

#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "vsnav/error.hpp"

namespace vsnav::report {

/// Writes `text` to `path` through `path`.partial and a rename, atomic on POSIX: a reader (or a run interrupted
/// while writing) sees the old file or the new one, never half of it. InputError when it cannot be written.
inline void write_text_file(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::path partial = path;
  partial += ".partial";
  {
    std::ofstream out(partial);
    if (!out) {
      throw InputError("cannot write '" + path.string() + "' (is the folder there and writable?)");
    }
    out << text;
    out.flush();
    if (!out) {
      throw InputError("cannot write '" + path.string() + "'");
    }
  }
  std::error_code error;
  std::filesystem::rename(partial, path, error);
  if (error) {
    throw InputError("cannot write '" + path.string() + "': " + error.message());
  }
}

}  // namespace vsnav::report
