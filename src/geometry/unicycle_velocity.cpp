#include "vsnav/geometry/unicycle_velocity.hpp"

#include <string>

#include "input_checks.hpp"

namespace vsnav::geometry {

Pose2 integrate_unicycle(const Pose2& world_T_robot, const UnicycleVelocity& u, double dt) {
  detail::require_finite(world_T_robot.x, "robot x");
  detail::require_finite(world_T_robot.y, "robot y");
  detail::require_finite(world_T_robot.theta, "robot heading");
  detail::require_finite(u.linear, "linear velocity");
  detail::require_finite(u.angular, "angular velocity");
  detail::require_finite(dt, "time step");
  if (dt < 0.0) {
    throw InputError("time step must be >= 0 (got " + std::to_string(dt) + " s)");
  }
  return unicycle_motion(world_T_robot, u.linear, u.angular, dt);
}

}  // namespace vsnav::geometry
