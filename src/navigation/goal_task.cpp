#include "vsnav/navigation/goal_task.hpp"

#include <algorithm>
#include <cmath>

#include "vsnav/control/goal_reaching.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/se3.hpp"

namespace vsnav::navigation {

namespace {

// [1] the final approach starts this many stop distances from the goal.
constexpr double kDockingRadius = 3.0;

// The laws that run as a SphericalGoalTask: every law on spherical features, and the switching scheme (on
// perspective points lifted to the sphere, for the perspective model).
bool runs_on_sphere(const ServoParams& servo) {
  return servo.features == FeatureModel::spherical || servo.law == kSwitchingLawName;
}

bool all_in_front(const std::array<Eigen::Vector3d, 4>& corners) {
  return std::all_of(corners.begin(), corners.end(), [](const Eigen::Vector3d& p) { return p.z() > 1e-3; });
}

// The final approach to the goal: υ = γ x_g, ω = −k θ, with x_g the goal's offset along the robot's heading,
// θ the heading error; the goal is reached when both are within the law's stop tolerances.
control::ServoOutput docking_command(const geometry::Pose2& goal_T_robot, const control::ServoLawParams& params) {
  const control::GoalReachingGains& gains = params.goal;
  const double heading = geometry::wrap_angle(goal_T_robot.theta);
  const double ahead = goal_T_robot.inverse().x;  // > 0: the goal is in front of the robot
  control::ServoOutput output;
  output.error_norm = std::hypot(goal_T_robot.x, goal_T_robot.y);
  output.at_goal = std::abs(ahead) < gains.stop_distance && std::abs(heading) < gains.stop_heading;
  if (!output.at_goal) {
    output.command.linear =
        std::clamp(gains.distance_gain * ahead, -params.max_linear_velocity, params.max_linear_velocity);
    output.command.angular =
        std::clamp(-gains.bearing_gain * heading, -params.max_angular_velocity, params.max_angular_velocity);
  }
  return output;
}

}  // namespace

GoalTask::GoalTask(const ServoParams& params, const MissionTarget& target)
    : params_(params),
      robot_T_cam_(target.robot_T_cam),
      camera_(target.camera),
      law_(runs_on_sphere(params) ? nullptr
                                  : control::make_servo_law(params.law, params.law_params, target.robot_T_cam)) {
  for (const Eigen::Vector2d& corner : target.reference_corners) {
    desired_points_.push_back((camera_.K_inverse() * corner.homogeneous()).head<2>());
  }
  if (runs_on_sphere(params)) {
    spherical_.emplace(params.law, params.law_params, params.switching, target.robot_T_cam,
                       params.switching_replan_offset, params.switching_replan_distance);
  }
}

control::ServoInput GoalTask::servo_input(const Eigen::Isometry3d& desired_T_camera,
                                          const std::array<Eigen::Vector3d, 4>& cam_corners,
                                          const TargetMemory& memory) const {
  control::ServoInput input;
  input.desired_T_current = desired_T_camera;
  const std::array<Eigen::Vector3d, 4> desired_corners = memory.corners_in(Eigen::Isometry3d::Identity());
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector3d& p = cam_corners[i];
    input.points.push_back({.current = {p.x() / p.z(), p.y() / p.z()},
                            .desired = desired_points_[i],
                            .current_depth = p.z(),
                            .desired_depth = desired_corners[i].z()});
  }
  return input;
}

// The point law's command for the camera at `desired_T_camera` (a real or predicted pose).
control::ServoOutput GoalTask::point_law_output(const Eigen::Isometry3d& desired_T_camera,
                                                const TargetMemory& memory) const {
  const std::array<Eigen::Vector3d, 4> corners = memory.corners_in(desired_T_camera);
  if (law_->needs_image_points() && !all_in_front(corners)) {
    return {};
  }
  return law_->compute(servo_input(desired_T_camera, corners, memory));
}

// The task on sphere points (THESIS §8) for the camera at `desired_T_camera`. Spherical features: the bearings of
// the corners there (the tracked pixels lifted, when measured); perspective: image points, undefined behind the
// image plane.
control::ServoOutput GoalTask::spherical_output(
    SphericalGoalTask& task, const Eigen::Isometry3d& desired_T_camera, const TargetMemory& memory,
    const std::optional<std::array<Eigen::Vector3d, 4>>& measured_bearings) const {
  const std::array<Eigen::Vector3d, 4> corners = memory.corners_in(desired_T_camera);
  if (params_.features == FeatureModel::perspective) {
    if (!all_in_front(corners)) {
      return {};
    }
    return task.compute(control::spherical_input(servo_input(desired_T_camera, corners, memory)));
  }
  return task.compute(spherical_target_view(corners, memory.corners_in(Eigen::Isometry3d::Identity()), desired_T_camera,
                                            measured_bearings));
}

GoalOutput GoalTask::compute(const TargetEstimate& estimate, const TargetMemory& memory) {
  GoalOutput output;
  if (estimate.state == TargetState::absent) {
    return output;
  }
  const geometry::Pose2 goal_T_robot = control::goal_T_robot_from_camera(estimate.desired_T_current, robot_T_cam_);
  output.goal_T_robot = goal_T_robot;
  control::ServoOutput servo =
      spherical_ ? spherical_output(*spherical_, estimate.desired_T_current, memory, estimate.bearings)
                 : point_law_output(estimate.desired_T_current, memory);
  if (law_ && law_->has_own_stop()) {
    // Final approach (docking): within a few centimetres the direction to the goal is the position estimate's
    // noise, and the law, which steers along it, swings the robot round. Inside kDockingRadius·stop_distance
    // (latched until twice that) the robot drives along its heading to cancel the goal's offset along it while
    // turning to the goal heading; the lateral offset the law leaves there is a few millimetres.
    const double e = goal_T_robot.translation().norm();
    const double radius = kDockingRadius * params_.law_params.goal.stop_distance;
    docking_ = e < radius || (docking_ && e < 2.0 * radius);
    if (docking_) {
      servo = docking_command(goal_T_robot, params_.law_params);
    }
  } else if (!(spherical_ && spherical_->has_own_stop()) && estimate.state == TargetState::visible) {
    // The laws without a stop of their own stop when the visual error has grown after decreasing (THESIS §6); on
    // spherical features the error is the law's own ‖e‖ of (θ, φ).
    servo.at_goal = growth_stop_.update(
        params_.features == FeatureModel::spherical
            ? servo.error_norm
            : control::image_point_error(servo_input(estimate.desired_T_current, estimate.cam_corners, memory)));
  }
  output.command = servo.command;
  output.at_goal = servo.at_goal;
  output.visual_error = visual_error(estimate, memory);
  return output;
}

// ‖s − s*‖ on the tracked pixels when the target is visible, on the estimated corners otherwise.
double GoalTask::visual_error(const TargetEstimate& estimate, const TargetMemory& memory) const {
  if (!all_in_front(estimate.cam_corners)) {
    return 0.0;
  }
  control::ServoInput input = servo_input(estimate.desired_T_current, estimate.cam_corners, memory);
  if (estimate.state == TargetState::visible && estimate.corners) {
    for (std::size_t i = 0; i < 4; ++i) {
      input.points[i].current = (camera_.K_inverse() * (*estimate.corners)[i].homogeneous()).head<2>();
    }
  }
  return control::image_point_error(input);
}

laser::ControlFunction GoalTask::predicted_controller(const TargetEstimate& estimate, const TargetMemory& memory,
                                                      const geometry::Pose2& scan_T_robot) const {
  const geometry::Pose2 robot_T_scan = scan_T_robot.inverse();
  const Eigen::Isometry3d cam_T_robot = robot_T_cam_.inverse();
  return [this, &estimate, &memory, robot_T_scan, cam_T_robot, task = spherical_](
             const geometry::Pose2& scan_T_predicted, double) mutable {
    const Eigen::Isometry3d now_T_predicted =
        cam_T_robot * geometry::to_isometry3(robot_T_scan * scan_T_predicted) * robot_T_cam_;
    const Eigen::Isometry3d desired_T_predicted = estimate.desired_T_current * now_T_predicted;
    return task ? spherical_output(*task, desired_T_predicted, memory, std::nullopt).command
                : point_law_output(desired_T_predicted, memory).command;
  };
}

std::optional<Command> GoalTask::replan(const TargetEstimate& estimate, const TargetMemory& memory) {
  if (!spherical_) {
    return std::nullopt;
  }
  spherical_->restart();
  return spherical_output(*spherical_, estimate.desired_T_current, memory, estimate.bearings).command;
}

}  // namespace vsnav::navigation
