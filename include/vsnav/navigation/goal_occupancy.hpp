#pragma once

// Someone standing on the goal (issue #23): the robot cannot stop where it should, and going round them leads
// nowhere. Near the goal, while a tracked obstacle's body comes within the robot's radius and the margin of the
// goal's position, the robot waits; once it has waited tracking.goal_wait, the mission fails saying so. Only with
// tracking, and only for the goal docked at (a route's last key view).

#include <optional>
#include <string>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/navigation/navigator_config.hpp"
#include "vsnav/navigation/obstacle_sensing.hpp"

namespace vsnav::navigation {

class GoalOccupancy {
 public:
  /// [m] the robot waits for an occupied goal only this near it (farther, the person may well be gone when it
  /// gets there).
  static constexpr double kNearGoal = 1.5;

  /// robot.radius, safety.min_clearance and tracking.goal_wait.
  explicit GoalOccupancy(const NavigatorConfig& config);

  /// This tick at `stamp` [s]: the robot at `odom_T_robot`, the goal task's estimate `goal_T_robot` (none: nothing to
  /// wait for), `docking`: the goal is the one the robot stops at.
  void update(double stamp, const ObstacleView& view, const geometry::Pose2& odom_T_robot,
              const std::optional<geometry::Pose2>& goal_T_robot, bool docking);

  /// The robot waits this tick: the goal near it is occupied.
  bool waiting() const { return since_.has_value(); }
  /// Why the mission fails once the robot has waited longer than tracking.goal_wait at `stamp` [s]; else nothing.
  std::optional<std::string> failure(double stamp) const;

 private:
  double reach_;       // [m] robot.radius + safety.min_clearance: a body nearer the goal than this is on it
  double wait_limit_;  // [s] tracking.goal_wait
  int occupant_ = 0;   // the track on the goal (its id)
  std::optional<double> since_;  // [s] when the wait began
};

}  // namespace vsnav::navigation
