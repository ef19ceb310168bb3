#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace vsnav {

/// Root of every exception vsnav throws. Exceptions are for misuse and bad input only; normal per-tick
/// events (a lost track, a degenerate RANSAC sample, an empty scan) are returned as values (DESIGN.md).
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A value handed to vsnav cannot be used: non-finite, out of range, degenerate. The message names the
/// offending argument and what was expected.
class InputError : public Error {
 public:
  using Error::Error;
};

/// A configuration file or option is wrong: an unknown key or a value out of its range. The message
/// starts with the key path (`robot.max_speed: ...`), which `key_path()` also returns; `problem()` is the rest.
/// Keys and values come from files and command lines, so `what()` shows control bytes as `\xNN`: a NUL in a
/// key would otherwise end the C string `what()` returns and cut the message short.
class ConfigError : public Error {
 public:
  ConfigError(std::string key_path, std::string problem)
      : Error(printable(key_path + ": " + problem)), key_path_(std::move(key_path)), problem_(std::move(problem)) {}

  const std::string& key_path() const noexcept { return key_path_; }

  /// What is wrong with the value at `key_path()`, exactly as it was given (control bytes unescaped).
  const std::string& problem() const noexcept { return problem_; }

 private:
  static std::string printable(const std::string& text) {
    static constexpr char kHex[] = "0123456789abcdef";
    std::string shown;
    shown.reserve(text.size());
    for (const char c : text) {
      const auto byte = static_cast<unsigned char>(c);
      if ((byte < 0x20 && c != '\n' && c != '\t') || byte == 0x7f) {
        shown += "\\x";
        shown += kHex[byte >> 4];
        shown += kHex[byte & 0xf];
      } else {
        shown += c;
      }
    }
    return shown;
  }

  std::string key_path_;
  std::string problem_;
};

}  // namespace vsnav
