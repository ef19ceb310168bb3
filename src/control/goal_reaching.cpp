#include "vsnav/control/goal_reaching.hpp"

#include <cmath>

#include "command_bounds.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::control {

geometry::Pose2 goal_T_robot_from_camera(const Eigen::Isometry3d& desired_T_current,
                                         const Eigen::Isometry3d& robot_T_cam) {
  const Eigen::Isometry3d goal_T_robot = robot_T_cam * desired_T_current * robot_T_cam.inverse();
  const Eigen::Matrix3d R = goal_T_robot.linear();
  // Heading: the direction of the robot's x axis projected on the floor.
  return {goal_T_robot.translation().x(), goal_T_robot.translation().y(), std::atan2(R(1, 0), R(0, 0))};
}

ServoOutput goal_reaching_command(const geometry::Pose2& goal_T_robot, const ServoLawParams& params) {
  validate(params);
  const GoalReachingGains& g = params.goal;
  const double e = std::hypot(goal_T_robot.x, goal_T_robot.y);
  const double heading = geometry::wrap_angle(goal_T_robot.theta);
  const double error_norm = std::hypot(e, heading);
  if (e < g.position_tolerance && std::abs(heading) < g.heading_tolerance) {
    return {{0.0, 0.0}, error_norm, true};
  }
  geometry::UnicycleVelocity command;
  if (e < g.position_tolerance) {
    // At the goal position the direction to it is undefined (and, from a noisy pose, random): turn on the
    // spot to the goal heading, the last step of the thesis's switching scheme (§8).
    command = {0.0, -g.bearing_gain * heading};
  } else {
    const double theta = std::atan2(-goal_T_robot.y, -goal_T_robot.x);  // direction robot → goal
    const double alpha = geometry::wrap_angle(theta - heading);
    const double sin_alpha_over_alpha = std::abs(alpha) < 1e-9 ? 1.0 : std::sin(alpha) / alpha;
    command.linear = g.distance_gain * e * std::cos(alpha);
    command.angular = g.bearing_gain * alpha +
                      g.distance_gain * std::cos(alpha) * sin_alpha_over_alpha * (alpha + g.heading_weight * theta);
  }
  return {detail::scale_into_bounds(command, params.max_linear_velocity, params.max_angular_velocity), error_norm,
          false};
}

GoalReachingServo::GoalReachingServo(const ServoLawParams& params, const Eigen::Isometry3d& robot_T_cam)
    : params_(params), robot_T_cam_(robot_T_cam) {
  validate(params_);
}

ServoOutput GoalReachingServo::compute(const ServoInput& input) const {
  return goal_reaching_command(goal_T_robot_from_camera(input.desired_T_current, robot_T_cam_), params_);
}

}  // namespace vsnav::control
