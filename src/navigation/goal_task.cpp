#include "vsnav/navigation/goal_task.hpp"

#include <algorithm>
#include <cmath>

#include "vsnav/control/goal_reaching.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/se3.hpp"

namespace vsnav::navigation {

namespace {

// The laws that run as a SphericalGoalTask: every law on spherical features, and the switching scheme (on
// perspective points lifted to the sphere, for the perspective model).
bool runs_on_sphere(const ServoParams& servo) {
  return servo.features == FeatureModel::spherical || servo.law == kSwitchingLawName;
}

bool all_in_front(const std::array<Eigen::Vector3d, 4>& corners) {
  return std::all_of(corners.begin(), corners.end(), [](const Eigen::Vector3d& p) { return p.z() > 1e-3; });
}

}  // namespace

GoalTask::GoalTask(const ServoParams& params, const MissionTarget& target, GoalEnd end)
    : params_(params),
      robot_T_cam_(target.robot_T_cam),
      camera_(target.camera),
      law_(runs_on_sphere(params) ? nullptr
                                  : control::make_servo_law(params.law, params.law_params, target.robot_T_cam)),
      docks_(end == GoalEnd::dock && law_ && law_->has_own_stop()),
      final_approach_(params.final_approach, params.law_params) {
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

bool GoalTask::has_own_stop() const { return law_ ? law_->has_own_stop() : spherical_->has_own_stop(); }

control::ServoOutput GoalTask::docking_output(const geometry::Pose2& goal_T_robot, control::FinalApproach& approach,
                                              bool& approaching, double stamp, bool drove) const {
  const bool was_approaching = approaching;
  approaching = control::final_approach_drives(goal_T_robot, approaching, params_.final_approach);
  if (approaching) {
    const geometry::UnicycleVelocity command =
        drove ? approach.update(goal_T_robot, stamp) : approach.hold(goal_T_robot, stamp);
    return {command, goal_T_robot.translation().norm(), approach.phase() == control::FinalApproachPhase::reached};
  }
  if (was_approaching) {
    approach.interrupt();
  }
  control::ServoOutput output = control::goal_reaching_command(
      control::staging_T_robot(goal_T_robot, params_.final_approach), params_.law_params);
  output.at_goal = false;  // at the staging pose, not the goal
  return output;
}

GoalOutput GoalTask::compute(double stamp, const TargetEstimate& estimate, const TargetMemory& memory, bool drove) {
  last_stamp_ = stamp;
  GoalOutput output;
  if (estimate.state == TargetState::absent) {
    return output;
  }
  const geometry::Pose2 goal_T_robot = control::goal_T_robot_from_camera(estimate.desired_T_current, robot_T_cam_);
  output.goal_T_robot = goal_T_robot;
  control::ServoOutput servo =
      spherical_ ? spherical_output(*spherical_, estimate.desired_T_current, memory, estimate.bearings)
                 : point_law_output(estimate.desired_T_current, memory);
  if (docks_) {
    const control::FinalApproachParams& docking = params_.final_approach;
    near_goal_ = goal_T_robot.translation().norm() < docking.staging_distance + 2.0 * docking.staging_radius;
    // Near the goal the law, which steers along the direction to the goal, swings the robot round a lateral
    // offset it cannot drive sideways: it drives to the staging pose on the goal's axis instead, and the final
    // approach removes what offset is left along the axis (final_approach.hpp).
    servo = docking_output(goal_T_robot, final_approach_, approaching_, stamp, drove);
    if (approaching_ && final_approach_.phase() == control::FinalApproachPhase::given_up) {
      output.unreachable = final_approach_.failure();
    }
    output.docked = approaching_ && final_approach_.phase() == control::FinalApproachPhase::reached;
  } else if (!has_own_stop() && estimate.state == TargetState::visible) {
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
  return [this, &estimate, &memory, robot_T_scan, cam_T_robot, task = spherical_, approach = final_approach_,
          approaching = approaching_](const geometry::Pose2& scan_T_predicted, double time) mutable {
    const Eigen::Isometry3d now_T_predicted =
        cam_T_robot * geometry::to_isometry3(robot_T_scan * scan_T_predicted) * robot_T_cam_;
    const Eigen::Isometry3d desired_T_predicted = estimate.desired_T_current * now_T_predicted;
    if (task) {
      return spherical_output(*task, desired_T_predicted, memory, std::nullopt).command;
    }
    if (docks_) {
      const geometry::Pose2 goal_T_predicted = control::goal_T_robot_from_camera(desired_T_predicted, robot_T_cam_);
      return docking_output(goal_T_predicted, approach, approaching, last_stamp_ + time, true).command;
    }
    return point_law_output(desired_T_predicted, memory).command;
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
