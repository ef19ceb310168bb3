#pragma once

// The last stage of a tick: the command the behaviour wants, within the base's limits, and the last line of
// defence. The command about to be sent loses its linear speed when, within safety.emergency_time, it would touch
// what the latest scan sees or what earlier scans saw where it cannot (behind the robot), or move the robot's leading
// edge where the laser has not looked (SeenSpace); and its linear speed falls as its path closes on an obstacle, to
// 0 at safety.min_clearance from it (keep_clearance_margin); a command slowed to under half its speed is turned by
// up to safety.steer_rate where that keeps more of it (a path grazing the margin bends along it). Turning in
// place cannot touch anything with a disk footprint; a robot held inside the margin is turned in place towards the
// direction along the nearest obstacle point (turn_along_margin), which the behaviour's law, regulating on its
// path, would not do. With tracking, a robot that stopping would leave in a walking person's way steps out of it
// (WalkerEvasion) whatever the behaviour wants. The laser's health is the behaviour machine's (safe-stop); the guard
// checks only while the laser is fine.

#include <optional>
#include <vector>

#include "vsnav/laser/collision_prediction.hpp"
#include "vsnav/navigation/navigator_config.hpp"
#include "vsnav/navigation/obstacle_sensing.hpp"
#include "vsnav/navigation/sensor_frame.hpp"
#include "vsnav/navigation/walker_evasion.hpp"

namespace vsnav::navigation {

class SafetyGuard {
 public:
  /// The robot's footprint and limits, the safety parameters, and whether avoidance (and so the guard) is on.
  explicit SafetyGuard(const NavigatorConfig& config);

  /// The command to send `dt` [s] after the previous one. `turning_round`: an avoidance is turning the robot round
  /// (AvoidanceOutput::turning_round), which the turn out of the margin follows.
  Command command_to_send(const Command& wanted, double dt, const ObstacleView& view, bool turning_round = false);

  /// The command sent on the previous tick (zero before the first).
  const Command& last_command() const { return last_command_; }
  /// The previous command was slowed, or turned into a step aside, for a moving obstacle (the robot yields).
  bool yielded() const { return yielded_; }

 private:
  Command emergency_checked(const Command& command, const ObstacleView& view) const;
  Command within_margins(const Command& command, const ObstacleView& view) const;
  void gather_moving(const ObstacleView& view);
  Command yielding(const Command& command, const ObstacleView& view) const;
  Command steered_along_margin(const Command& limited, const Command& guarded_command, double dt,
                               const ObstacleView& view) const;
  std::optional<double> turn_out_of_margin(const Command& wanted, double dt, const ObstacleView& view,
                                           bool turning_round) const;

  bool enabled_;
  control::VelocityLimits limits_;
  double radius_;               // [m] the robot's disk
  laser::Footprint footprint_;  // the robot's body, without the prediction margin
  laser::CollisionPredictionParams emergency_;
  ClearanceMarginParams margin_;
  laser::CollisionPredictionParams yield_;   // the prediction over tracking.yield_time
  ClearanceMarginParams remembered_margin_;  // wider by half the memory's cell diagonal: a kept point stands for its cell
  WalkerEvasion evasion_;
  Command last_command_;
  bool yielded_ = false;
  laser::PointGroups moving_;                     // this tick's moving obstacles (capacity reused)
  std::vector<Eigen::Vector2d> moving_velocities_;  // [m/s] theirs, in the scan's frame
  laser::PointGroups still_;                      // this tick's other clusters
};

}  // namespace vsnav::navigation
