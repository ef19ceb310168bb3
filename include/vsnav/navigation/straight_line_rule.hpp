#pragma once

// The thesis's second way to end an avoidance (THESIS §7, avoidance.deactivation = straight-line): a virtual
// line-following law (χ = 0) towards the target, on odometry, computed but never applied, decides when the robot
// may leave the obstacle: once |ω_co| > |ω_virtual| with the same sign. λ then ramps down as after an escape.

#include <Eigen/Core>
#include <optional>

#include "vsnav/control/path_following.hpp"
#include "vsnav/geometry/pose2.hpp"

namespace vsnav::navigation {

class StraightLineRule {
 public:
  /// `release_step` [1] in (0, 1]: λ's decrease per tick once released; `linear_velocity` [m/s] υ of the virtual law.
  StraightLineRule(const control::PathFollowingGains& gains, double linear_velocity, double release_step);

  /// A new avoidance starts at `odom_T_robot`: the line runs from there towards the goal (`goal_in_robot`, robot
  /// frame), or along the robot's heading when the goal is not known.
  void start(const geometry::Pose2& odom_T_robot, const std::optional<Eigen::Vector2d>& goal_in_robot);

  /// The bound on λ once the rule has released the robot, nothing before; `avoidance_angular` is ω_co [rad/s].
  std::optional<double> lambda_bound(double lambda, double avoidance_angular, const geometry::Pose2& odom_T_robot);

 private:
  control::PathFollowingGains gains_;
  double linear_velocity_;
  double release_step_;
  Eigen::Vector2d line_point_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d line_direction_ = Eigen::Vector2d::UnitX();
  bool released_ = false;
  double released_lambda_ = 0.0;
};

}  // namespace vsnav::navigation
