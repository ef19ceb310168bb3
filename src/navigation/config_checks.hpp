#pragma once

// Private to the navigation module: range checks that turn a bad parameter into a ConfigError naming its key
// path and the allowed range.

#include <cmath>
#include <sstream>
#include <string>
#include <string_view>

#include "vsnav/error.hpp"

namespace vsnav::navigation::detail {

inline std::string format_number(double value) {
  std::ostringstream stream;
  stream << value;
  return stream.str();
}

inline std::string key(std::string_view prefix, std::string_view name) {
  return prefix.empty() ? std::string(name) : std::string(prefix) + "." + std::string(name);
}

/// value > 0 and finite.
inline void require_positive(double value, std::string_view prefix, std::string_view name, std::string_view unit = "") {
  if (!std::isfinite(value) || value <= 0.0) {
    throw ConfigError(key(prefix, name), "must be > 0" + std::string(unit.empty() ? "" : " ") + std::string(unit) +
                                             " (got " + format_number(value) + ")");
  }
}

/// lo < value ≤ hi (lo_open) or lo ≤ value ≤ hi, finite.
inline void require_in(double value, double lo, double hi, std::string_view prefix, std::string_view name,
                       bool lo_open = false) {
  const bool inside = std::isfinite(value) && (lo_open ? value > lo : value >= lo) && value <= hi;
  if (!inside) {
    throw ConfigError(key(prefix, name), "must be in " + std::string(lo_open ? "(" : "[") + format_number(lo) + ", " +
                                             format_number(hi) + "] (got " + format_number(value) + ")");
  }
}

}  // namespace vsnav::navigation::detail
