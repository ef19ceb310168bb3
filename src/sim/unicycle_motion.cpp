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

UnicycleVelocity clamp_velocity(const UnicycleVelocity& command, const MotionLimits& limits) {
  if (!std::isfinite(command.v) || !std::isfinite(command.omega)) {
    throw InputError("velocity command is not finite (v = " + std::to_string(command.v) +
                     ", omega = " + std::to_string(command.omega) + ")");
  }
  return {std::clamp(command.v, -limits.max_speed, limits.max_speed),
          std::clamp(command.omega, -limits.max_turn_rate, limits.max_turn_rate)};
}

geometry::Pose2 integrate_unicycle(const geometry::Pose2& world_T_robot, const UnicycleVelocity& velocity, double dt) {
  if (!(dt >= 0.0 && std::isfinite(dt))) {
    throw InputError("integrate_unicycle: dt must be finite and ≥ 0 s (got " + std::to_string(dt) + ")");
  }
  const double turn = velocity.omega * dt;
  const double distance = velocity.v * dt;
  // Displacement in the robot frame along the arc: chord length 2 (υ/ω) sin(ωdt/2) at half the turn; the
  // sinc form stays exact as ω → 0.
  const double half = 0.5 * turn;
  const double sinc_half = std::abs(half) < 1e-9 ? 1.0 - half * half / 6.0 : std::sin(half) / half;
  const double chord = distance * sinc_half;
  const geometry::Pose2 robot_T_next{chord * std::cos(half), chord * std::sin(half), turn};
  return world_T_robot * robot_T_next;
}

}  // namespace vsnav::sim
