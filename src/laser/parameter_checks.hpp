#pragma once

// Private to the laser module: range checks that turn a bad parameter into a ConfigError naming it.

#include <cmath>
#include <string>

#include "vsnav/error.hpp"

namespace vsnav::laser::detail {

/// `value` [unit] must be finite and > 0; `key` is the parameter's key path.
inline void require_positive(double value, const std::string& key, const std::string& unit) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw ConfigError(key, "must be a finite value > 0 " + unit + " (got " + std::to_string(value) + ")");
  }
}

}  // namespace vsnav::laser::detail
