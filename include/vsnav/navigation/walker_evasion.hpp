#pragma once

// Stepping out of a person's way (issue #23). Stopping keeps the robot from driving into anyone, not anyone from
// walking into it: the simulated people keep to their paths, and a real one may be looking at a phone. When the
// robot, stopping now, would still come within the margin of a moving obstacle where its velocity takes it within
// tracking.evade_time, it takes, among a grid of commands over the base's whole range, the one whose path keeps
// farthest from the moving obstacles (up to the margin) while it touches nothing within the emergency time and
// keeps its leading edge in seen space; among equally good ones, the nearest to the behaviour's.

#include <Eigen/Core>
#include <optional>
#include <span>

#include "vsnav/laser/collision_prediction.hpp"
#include "vsnav/laser/point_groups.hpp"
#include "vsnav/navigation/navigator_config.hpp"
#include "vsnav/navigation/obstacle_sensing.hpp"

namespace vsnav::navigation {

/// The scan's obstacles split by motion, in its frame: the still ones and the moving ones with their velocities.
struct SeparatedObstacles {
  const laser::PointGroups& still;
  const laser::PointGroups& moving;
  std::span<const Eigen::Vector2d> velocities;  //!< [m/s] one per moving group
};

class WalkerEvasion {
 public:
  /// The robot's disk and limits, safety.min_clearance, safety.emergency_time and tracking.evade_time.
  explicit WalkerEvasion(const NavigatorConfig& config);

  /// The command to step aside with, or nothing where stopping keeps the margin to every moving obstacle over
  /// evade_time (or no command does better than stopping). Each candidate is predicted from `last` (the command
  /// being executed), its speeds changing at the base's accelerations; `wanted`: the behaviour's command.
  std::optional<Command> step_aside(const Command& wanted, const Command& last, const ObstacleView& view,
                                    const SeparatedObstacles& obstacles) const;

  /// [m] the least clearance, capped at the margin, of the robot's disk to the moving obstacles over evade_time
  /// when it goes from `last` to `target` at the base's accelerations (from the pose `scan_T_robot`).
  double least_clearance_to_moving(const Command& target, const Command& last, const geometry::Pose2& scan_T_robot,
                                   const SeparatedObstacles& obstacles) const;

 private:
  bool safe_from_the_still(const Command& target, const Command& last, const ObstacleView& view,
                           const laser::PointGroups& still) const;

  control::VelocityLimits limits_;
  double radius_;         // [m] the robot's disk
  double margin_;         // [m] safety.min_clearance
  double evade_time_;     // [s] tracking.evade_time; 0: no evasion
  laser::CollisionPredictionParams emergency_;
};

}  // namespace vsnav::navigation
