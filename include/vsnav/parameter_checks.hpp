#pragma once

// The range checks every module's parameter validation uses: a bad value becomes a ConfigError naming its
// key path (`prefix.name`) and the allowed range, so a user can find the line of the YAML file to fix.

#include <cmath>
#include <sstream>
#include <string>
#include <string_view>

#include "vsnav/error.hpp"

namespace vsnav {

/// `value` as a user would type it (shortest round-trip form of a double).
inline std::string format_number(double value) {
  std::ostringstream stream;
  stream << value;
  return stream.str();
}

/// "prefix.name", or "name" when the prefix is empty.
inline std::string join_key(std::string_view prefix, std::string_view name) {
  return prefix.empty() ? std::string(name) : std::string(prefix) + "." + std::string(name);
}

/// value > 0 and finite; `unit` (e.g. "m") goes into the message.
inline void require_positive(double value, std::string_view prefix, std::string_view name, std::string_view unit = "") {
  if (!std::isfinite(value) || value <= 0.0) {
    throw ConfigError(join_key(prefix, name), "must be > 0" + std::string(unit.empty() ? "" : " ") + std::string(unit) +
                                                  " (got " + format_number(value) + ")");
  }
}

/// value ≥ 0 and finite.
inline void require_non_negative(double value, std::string_view prefix, std::string_view name) {
  if (!std::isfinite(value) || value < 0.0) {
    throw ConfigError(join_key(prefix, name), "must be >= 0 (got " + format_number(value) + ")");
  }
}

/// lo < value < hi, finite.
inline void require_open_interval(double value, double lo, double hi, std::string_view prefix, std::string_view name) {
  if (!std::isfinite(value) || value <= lo || value >= hi) {
    throw ConfigError(join_key(prefix, name), "must be in (" + format_number(lo) + ", " + format_number(hi) +
                                                  ") (got " + format_number(value) + ")");
  }
}

/// lo ≤ value ≤ hi (or lo < value ≤ hi with `lo_open`), finite.
inline void require_in(double value, double lo, double hi, std::string_view prefix, std::string_view name,
                       bool lo_open = false) {
  const bool inside = std::isfinite(value) && (lo_open ? value > lo : value >= lo) && value <= hi;
  if (!inside) {
    throw ConfigError(join_key(prefix, name), "must be in " + std::string(lo_open ? "(" : "[") + format_number(lo) +
                                                  ", " + format_number(hi) + "] (got " + format_number(value) + ")");
  }
}

/// An argument (not a configured parameter) that must be finite: InputError naming `what`.
inline void require_finite_argument(double value, std::string_view what) {
  if (!std::isfinite(value)) {
    throw InputError(std::string(what) + " is not finite (" + format_number(value) + ")");
  }
}

}  // namespace vsnav
