#pragma once

// Private to the control module: checks shared by the servo laws.

#include <string>

#include "vsnav/control/servo_law.hpp"
#include "vsnav/parameter_checks.hpp"

namespace vsnav::control::detail {

/// At least `minimum` current points, as many desired ones, and (when `need_depths`) one depth > 0 per point.
inline void require_points(const ServoInput& input, std::size_t minimum, bool need_current_depths,
                           bool need_desired_depths, std::string_view law) {
  const std::size_t n = input.current_points.size();
  const std::string prefix = std::string(law) + ": ";
  if (n < minimum) {
    throw InputError(prefix + "needs at least " + std::to_string(minimum) + " points (got " + std::to_string(n) + ")");
  }
  if (input.desired_points.size() != n) {
    throw InputError(prefix + std::to_string(n) + " current points but " +
                     std::to_string(input.desired_points.size()) + " desired points");
  }
  const auto check_depths = [&](const std::vector<double>& depths, const char* which) {
    if (depths.size() != n) {
      throw InputError(prefix + std::to_string(n) + " points but " + std::to_string(depths.size()) + " " + which);
    }
    for (const double z : depths) {
      if (!(z > 0.0) || !std::isfinite(z)) {
        throw InputError(prefix + which + " must be > 0 (got " + format_number(z) + ")");
      }
    }
  };
  if (need_current_depths) {
    check_depths(input.current_depths, "current depths");
  }
  if (need_desired_depths) {
    check_depths(input.desired_depths, "desired depths");
  }
}

}  // namespace vsnav::control::detail
