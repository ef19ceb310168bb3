#pragma once

// Private to the control module: the checks that turn out-of-range parameters into ConfigError and bad
// arguments into InputError, with messages naming the parameter and the allowed range.

#include <cmath>
#include <sstream>
#include <string>
#include <string_view>

#include "vsnav/error.hpp"

namespace vsnav::control::detail {

inline std::string format_number(double value) {
  std::ostringstream stream;
  stream << value;
  return stream.str();
}

inline std::string key(std::string_view prefix, std::string_view name) {
  return prefix.empty() ? std::string(name) : std::string(prefix) + "." + std::string(name);
}

/// value > 0 and finite.
inline void require_positive(double value, std::string_view prefix, std::string_view name) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw ConfigError(key(prefix, name), "must be > 0 (got " + format_number(value) + ")");
  }
}

/// value ≥ 0 and finite.
inline void require_non_negative(double value, std::string_view prefix, std::string_view name) {
  if (!std::isfinite(value) || value < 0.0) {
    throw ConfigError(key(prefix, name), "must be >= 0 (got " + format_number(value) + ")");
  }
}

/// lo < value < hi, finite.
inline void require_open_interval(double value, double lo, double hi, std::string_view prefix, std::string_view name) {
  if (!std::isfinite(value) || value <= lo || value >= hi) {
    throw ConfigError(key(prefix, name), "must be in (" + format_number(lo) + ", " + format_number(hi) + ") (got " +
                                             format_number(value) + ")");
  }
}

inline void require_finite_argument(double value, std::string_view what) {
  if (!std::isfinite(value)) {
    throw InputError(std::string(what) + " is not finite (" + format_number(value) + ")");
  }
}

}  // namespace vsnav::control::detail
