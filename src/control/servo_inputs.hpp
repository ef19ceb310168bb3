#pragma once

// Private to the control module: checks shared by the servo laws.

#include <string>

#include "vsnav/control/servo_law.hpp"
#include "vsnav/parameter_checks.hpp"

namespace vsnav::control::detail {

/// At least `minimum` points and, where a law needs them, each point's current (desired) depth, > 0.
inline void require_points(const ServoInput& input, std::size_t minimum, bool need_current_depths,
                           bool need_desired_depths, std::string_view law) {
  const std::size_t n = input.points.size();
  const std::string prefix = std::string(law) + ": ";
  if (n < minimum) {
    throw InputError(prefix + "needs at least " + std::to_string(minimum) + " points (got " + std::to_string(n) + ")");
  }
  const auto check_depth = [&](const std::optional<double>& depth, std::size_t point, const char* which) {
    if (!depth) {
      throw InputError(prefix + "point " + std::to_string(point) + " has no " + which);
    }
    if (!(*depth > 0.0) || !std::isfinite(*depth)) {
      throw InputError(prefix + which + " must be > 0 (got " + format_number(*depth) + ")");
    }
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (need_current_depths) {
      check_depth(input.points[i].current_depth, i, "current depth");
    }
    if (need_desired_depths) {
      check_depth(input.points[i].desired_depth, i, "desired depth");
    }
  }
}

}  // namespace vsnav::control::detail
