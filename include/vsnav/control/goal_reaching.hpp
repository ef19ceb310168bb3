#pragma once

// A law that ends at the desired pose despite the nonholonomy (THESIS §6's remark, §8's motivation for
// switching): a smooth time-invariant law on the robot's pose relative to the goal (Aicardi, Casalino,
// Bicchi & Balestrino 1995, "Closed loop steering of unicycle-like vehicles via Lyapunov techniques"),
// the pose coming from the homography decomposition (ServoInput::desired_T_current).
//
// In the goal frame (the robot frame at the desired pose) the robot is at distance e, the direction from
// it to the goal makes the angle θ with the goal's x axis and the angle α = θ − φ with the robot's heading
// φ. Then ė = −υ cos α, α̇ = −ω + υ sin α / e, θ̇ = υ sin α / e, and
//     υ = γ e cos α,   ω = k α + γ (cos α sin α / α) (α + h θ)
// makes V = ½(e² + α² + h θ²) decrease to 0: e, α, θ → 0, so φ → 0 as well. Both commands are scaled
// by one factor when a bound is hit (the path's curvature is kept). Within stop_distance of the goal the
// direction to it is meaningless (noise decides it), so the law turns on the spot to the goal heading
// instead, as the last step of THESIS §8's switching scheme does; it stops within stop_heading.

#include <Eigen/Geometry>

#include "vsnav/control/servo_law.hpp"
#include "vsnav/geometry/pose2.hpp"

namespace vsnav::control {

/// The robot's pose in the goal frame from the camera's pose in the desired camera frame, both cameras
/// mounted at `robot_T_cam`: goal_T_robot = robot_T_cam · desired_T_current · robot_T_cam⁻¹, projected on
/// the floor.
geometry::Pose2 goal_T_robot_from_camera(const Eigen::Isometry3d& desired_T_current, const Eigen::Isometry3d& robot_T_cam);

/// The Aicardi law for the robot at `goal_T_robot`, and whether it has stopped.
ServoOutput goal_reaching_command(const geometry::Pose2& goal_T_robot, const ServoLawParams& params);

class GoalReachingServo final : public ServoLaw {
 public:
  GoalReachingServo(const ServoLawParams& params, const Eigen::Isometry3d& robot_T_cam);
  std::string_view name() const override { return "goal-reaching"; }
  ServoOutput compute(const ServoInput& input) const override;
  bool needs_image_points() const override { return false; }
  bool has_own_stop() const override { return true; }

 private:
  ServoLawParams params_;
  Eigen::Isometry3d robot_T_cam_;
};

}  // namespace vsnav::control
