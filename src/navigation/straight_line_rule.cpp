#include "vsnav/navigation/straight_line_rule.hpp"

#include <algorithm>
#include <cmath>

#include "vsnav/geometry/path_error.hpp"

namespace vsnav::navigation {

StraightLineRule::StraightLineRule(const control::PathFollowingGains& gains, double linear_velocity,
                                   double release_step)
    : gains_(gains), linear_velocity_(linear_velocity), release_step_(release_step) {}

void StraightLineRule::start(const geometry::Pose2& odom_T_robot, const std::optional<Eigen::Vector2d>& goal_in_robot) {
  released_ = false;
  line_point_ = odom_T_robot.translation();
  line_direction_ = odom_T_robot.rotation() * Eigen::Vector2d::UnitX();
  if (goal_in_robot && goal_in_robot->norm() > 1e-6) {
    line_direction_ = odom_T_robot.rotation() * goal_in_robot->normalized();
  }
}

std::optional<double> StraightLineRule::lambda_bound(double lambda, double avoidance_angular,
                                                     const geometry::Pose2& odom_T_robot) {
  const geometry::PathError line_error = geometry::path_error(
      geometry::project_on_line(odom_T_robot.translation(), line_point_, line_direction_), odom_T_robot.theta);
  const double omega_virtual = control::path_following_omega(linear_velocity_, line_error, gains_);
  if (!released_ && std::abs(avoidance_angular) > std::abs(omega_virtual) && avoidance_angular * omega_virtual > 0.0) {
    released_ = true;
    released_lambda_ = lambda;
  }
  if (!released_) {
    return std::nullopt;
  }
  released_lambda_ = std::max(0.0, released_lambda_ - release_step_);
  return released_lambda_;
}

}  // namespace vsnav::navigation
