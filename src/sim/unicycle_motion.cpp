#include "vsnav/sim/unicycle_motion.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::sim {

void MotionLimits::validate() const {
  if (!(max_speed > 0.0 && std::isfinite(max_speed))) {
    throw InputError("motion limits: max_speed must be finite and > 0 m/s (got " + std::to_string(max_speed) + ")");
  }
  if (!(max_turn_rate > 0.0 && std::isfinite(max_turn_rate))) {
    throw InputError("motion limits: max_turn_rate must be finite and > 0 rad/s (got " +
                     std::to_string(max_turn_rate) + ")");
  }
}

geometry::UnicycleVelocity clamp_velocity(const geometry::UnicycleVelocity& command, const MotionLimits& limits) {
  if (!std::isfinite(command.linear) || !std::isfinite(command.angular)) {
    throw InputError("velocity command is not finite (v = " + std::to_string(command.linear) +
                     ", omega = " + std::to_string(command.angular) + ")");
  }
  return {std::clamp(command.linear, -limits.max_speed, limits.max_speed),
          std::clamp(command.angular, -limits.max_turn_rate, limits.max_turn_rate)};
}

}  // namespace vsnav::sim
