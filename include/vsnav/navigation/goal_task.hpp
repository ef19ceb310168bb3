#pragma once

// The goal task (THESIS §6, §8): visual servoing on the tracked or virtual target, computed once per tick. It
// owns its law (a point law of vsnav::control, or a SphericalGoalTask for servo.features = spherical and the
// switching scheme), the reference points s*, the docking of the goal-reaching law (to the staging pose behind
// the goal, then control::FinalApproach) and the error-growth stop of the laws that have no stop of their own.
// Motion prediction asks it for its controller at predicted poses without advancing it.

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vsnav/control/final_approach.hpp"
#include "vsnav/control/servo_law.hpp"
#include "vsnav/geometry/pose2.hpp"
#include "vsnav/laser/collision_prediction.hpp"
#include "vsnav/navigation/mission_target.hpp"
#include "vsnav/navigation/navigator_config.hpp"
#include "vsnav/navigation/sensor_frame.hpp"
#include "vsnav/navigation/spherical_goal_task.hpp"
#include "vsnav/navigation/target_memory.hpp"

namespace vsnav::navigation {

struct GoalOutput {
  Command command;       //!< q̇_go (zero without a target, or at the goal)
  bool at_goal = false;  //!< the task's stop holds: its own (goal-reaching, switching) or the error-growth stop
  /// The final approach has arrived within the tolerances: a stop that an avoidance under way does not put off (an
  /// obstacle beside the goal would otherwise take the robot away from it again).
  bool docked = false;
  /// The robot relative to the goal as the estimate puts it (goal frame); absent without a target.
  std::optional<geometry::Pose2> goal_T_robot;
  double visual_error = 0.0;  //!< [1] ‖s − s*‖ over the four corners, normalized (0 when a corner is behind)
  /// The final approach gave up: why (the mission fails).
  std::optional<std::string> unreachable;
};

/// How a goal task ends: docked at its goal pose, or passed through it (a route's intermediate key views).
enum class GoalEnd { dock, pass };

class GoalTask {
 public:
  /// Throws ConfigError for an unknown law or invalid parameters.
  GoalTask(const ServoParams& params, const MissionTarget& target, GoalEnd end = GoalEnd::dock);

  /// This tick's command on the target estimate at time `stamp` [s]; advances the switching step, the final
  /// approach and the error-growth stop. `drove`: the task's command drove the robot since the last compute (the
  /// final approach holds while an avoidance does, navigation::goal_task_drives).
  GoalOutput compute(double stamp, const TargetEstimate& estimate, const TargetMemory& memory, bool drove = true);

  /// The task's controller at predicted poses of the robot (frame of the obstacle model's scan, the robot now at
  /// `scan_T_robot`), for motion prediction (THESIS §4 step 4): the law alone, on the target as the memory puts it
  /// from there, with a copy of the switching scheme and of the docking. `estimate` and `memory` must outlive it.
  laser::ControlFunction predicted_controller(const TargetEstimate& estimate, const TargetMemory& memory,
                                              const geometry::Pose2& scan_T_robot) const;

  /// Whether the robot docks (since the last compute): the final approach drives it, or the task docks and the robot
  /// is within the reach of its corridor from the goal (staging_distance + 2 staging_radius), heading for the
  /// staging pose. Motion prediction grows the body by the docking's margin then: a staging pose beside a wall is
  /// within safety.prediction_margin of it, and every path there would be a predicted collision that the avoidance
  /// takes the robot away from.
  bool docking() const { return approaching_ || near_goal_; }

  /// After an avoidance moved the robot off the path the switching scheme planned: the spherical task plans
  /// again from its first step, and this is its command now; nothing for the point laws.
  std::optional<Command> replan(const TargetEstimate& estimate, const TargetMemory& memory);

 private:
  control::ServoInput servo_input(const Eigen::Isometry3d& desired_T_camera,
                                  const std::array<Eigen::Vector3d, 4>& cam_corners, const TargetMemory& memory) const;
  control::ServoOutput point_law_output(const Eigen::Isometry3d& desired_T_camera, const TargetMemory& memory) const;
  control::ServoOutput spherical_output(SphericalGoalTask& task, const Eigen::Isometry3d& desired_T_camera,
                                        const TargetMemory& memory,
                                        const std::optional<std::array<Eigen::Vector3d, 4>>& measured_bearings) const;
  double visual_error(const TargetEstimate& estimate, const TargetMemory& memory) const;
  // Whether the law (or the switching scheme) stops at the goal by itself; the others stop on the error's growth.
  bool has_own_stop() const;
  // The goal-reaching law's docking for the robot at `goal_T_robot`: to the staging pose, then the final approach
  // (`approach`, latched by `approaching`; held unless the task `drove`).
  control::ServoOutput docking_output(const geometry::Pose2& goal_T_robot, control::FinalApproach& approach,
                                      bool& approaching, double stamp, bool drove) const;

  ServoParams params_;
  Eigen::Isometry3d robot_T_cam_;
  geometry::PinholeCamera camera_;
  std::vector<Eigen::Vector2d> desired_points_;  // s*: the reference corners, normalized
  std::unique_ptr<control::ServoLaw> law_;       // the point law, unless the task runs on the sphere
  std::optional<SphericalGoalTask> spherical_;   // the task on sphere points (spherical_goal_task.hpp)
  bool docks_ = true;                            // GoalEnd::dock: the goal-reaching law docks (staging, final approach)
  control::FinalApproach final_approach_;        // the goal-reaching law's end (used only with that law)
  bool approaching_ = false;                     // the final approach is under way
  bool near_goal_ = false;                       // a docking task's robot within its corridor's reach of the goal
  double last_stamp_ = 0.0;                      // [s] of the last compute
  control::ErrorGrowthStop growth_stop_;         // the stop of the laws that have none of their own
};

}  // namespace vsnav::navigation
