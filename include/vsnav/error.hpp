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
/// starts with the key path (`robot.max_speed: ...`), which `key_path()` also returns.
class ConfigError : public Error {
 public:
  ConfigError(std::string key_path, const std::string& problem)
      : Error(key_path + ": " + problem), key_path_(std::move(key_path)) {}

  const std::string& key_path() const noexcept { return key_path_; }

 private:
  std::string key_path_;
};

}  // namespace vsnav
