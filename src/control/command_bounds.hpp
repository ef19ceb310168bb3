#pragma once

// Private to the control module: bounding a command while keeping its curvature.

#include <algorithm>
#include <cmath>

#include "vsnav/control/unicycle.hpp"

namespace vsnav::control::detail {

/// (υ, ω) scaled by one factor ≤ 1 so that |υ| ≤ max_linear and |ω| ≤ max_angular: the path the robot
/// follows (its curvature ω/υ) is kept, only the speed along it changes.
inline geometry::UnicycleVelocity scale_into_bounds(const geometry::UnicycleVelocity& command, double max_linear, double max_angular) {
  double scale = 1.0;
  if (std::abs(command.linear) > max_linear) {
    scale = std::min(scale, max_linear / std::abs(command.linear));
  }
  if (std::abs(command.angular) > max_angular) {
    scale = std::min(scale, max_angular / std::abs(command.angular));
  }
  return {command.linear * scale, command.angular * scale};
}

}  // namespace vsnav::control::detail
