#pragma once

#include <Eigen/Core>

namespace vsnav::geometry {

/// A rigid motion of the floor plane: position (x, y) [m] and heading θ [rad], the pose `a_T_b` of frame b
/// in frame a. Compose right to left like the frame names: `world_T_robot * robot_T_laser` is
/// `world_T_laser`. Every operation returns its heading in [−π, π].
struct Pose2 {
  double x = 0.0;      //!< [m]
  double y = 0.0;      //!< [m]
  double theta = 0.0;  //!< [rad] heading, counter-clockwise from the x axis

  Eigen::Vector2d translation() const { return {x, y}; }
  Eigen::Matrix2d rotation() const;

  /// `b_T_a` for this `a_T_b`.
  Pose2 inverse() const;

  /// Coordinates in frame a of a point given in frame b.
  Eigen::Vector2d transform(const Eigen::Vector2d& b_point) const;

  /// `a_T_b * b_T_c = a_T_c`.
  Pose2 operator*(const Pose2& b_T_c) const;
  Eigen::Vector2d operator*(const Eigen::Vector2d& b_point) const { return transform(b_point); }
};

/// The pose of frame b seen from frame a, `a_T_b = world_T_a⁻¹ · world_T_b`.
Pose2 between(const Pose2& world_T_a, const Pose2& world_T_b);

/// The pose reached from `world_T_robot` after `dt` [s] at constant forward speed `linear` [m/s] and turn
/// rate `angular` [rad/s, > 0 counter-clockwise]: the exact solution of the unicycle ẋ = υ cos θ,
/// ẏ = υ sin θ, θ̇ = ω (THESIS §5), an arc of radius υ/ω or a straight segment, not an Euler step.
/// Every module that moves a robot (control laws' simulations, collision prediction, the simulator)
/// moves it with this. A negative `dt` moves backwards in time.
Pose2 unicycle_motion(const Pose2& world_T_robot, double linear, double angular, double dt);

}  // namespace vsnav::geometry
