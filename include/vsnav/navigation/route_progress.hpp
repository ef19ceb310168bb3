#pragma once

// The progress of a route's repeat (docs/navigation.md, "Routes"): which key view the robot drives to (the leg),
// when it passes an intermediate key view (within a tolerance, without stopping: only the last one is docked at),
// where the next key view is by the pose taught between the two (to look for a landmark out of view at the switch),
// and the command across a switch, the one sent before it faded into the new leg's so that υ and ω stay continuous.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/navigation/route.hpp"
#include "vsnav/navigation/sensor_frame.hpp"

namespace vsnav::navigation {

struct RouteParams {
  /// [m] an intermediate key view is passed when the robot's estimated distance to its pose falls below this, > 0
  double pass_tolerance = 0.25;
  /// [s] after a switch the command sent before it fades linearly into the new leg's over this, > 0
  double blend_time = 1.0;
  /// [m/s] towards an intermediate key view the robot moves forward at least pass_speed · (1 + cos β) / 2, β the
  /// key view's bearing: a key view abeam or behind is turned to on an arc, not on the spot, ≥ 0
  double pass_speed = 0.1;
  /// [s] the next key view's landmark, expected in view by the taught pose but not found yet, is looked for at most
  /// this often (the detector's cost while it is too far or behind a door frame), ≥ 0
  double look_period = 0.2;
  /// every key view is docked at as the last one is, and the next leg begins from there: the naive chain of
  /// single missions (`vsnav batch --method stop-at-each-key`), not a repeat
  bool dock_at_each_key = false;
};

/// Throws ConfigError (`<key_path>.pass_tolerance`, …) for a value that is not > 0 and finite.
void validate(const RouteParams& params, const std::string& key_path = "route");

class RouteProgress {
 public:
  /// Over the key views of `route` (validated: InputError naming the key path). ConfigError for bad params.
  RouteProgress(const Route& route, const RouteParams& params = {});

  std::size_t leg() const { return leg_; }  //!< the index of the key view driven to
  std::size_t legs() const { return previous_T_keys_.size(); }
  bool on_last_leg() const { return leg_ + 1 == legs(); }

  /// One tick at `stamp` [s]: `key_T_robot` is the robot in the frame of the current key view as estimated (from
  /// the target, tracked or estimated while lost; nothing without an estimate), `odom_T_robot` the odometry,
  /// `sent` the command the base was last sent, `docked` whether the goal task's stop criterion holds there.
  /// Passing an intermediate key view (docking at it, with dock_at_each_key) switches to the next leg (true); the
  /// last leg never switches.
  bool update(double stamp, const std::optional<geometry::Pose2>& key_T_robot, const geometry::Pose2& odom_T_robot,
              const Command& sent, bool docked = false);

  /// The current key view in the odometry frame as the route taught it from the previous one, known from the
  /// first switch on (where the robot looks for a landmark not in view yet); nothing on the first leg.
  const std::optional<geometry::Pose2>& odom_T_key() const { return odom_T_key_; }

  /// The goal task's `command` towards the key view at `key_T_robot` (the robot in its frame): on an intermediate
  /// leg its linear speed raised to the passing floor (RouteParams::pass_speed), not stopping to turn; on the
  /// last leg (docked at) and with dock_at_each_key, `command` itself.
  Command passing_command(const Command& command, const geometry::Pose2& key_T_robot) const;

  /// What to send at `stamp` [s] for the leg's own `command`: within blend_time of a switch, the command sent
  /// before it faded linearly into this one; else `command` itself.
  Command blend(double stamp, const Command& command) const;

 private:
  RouteParams params_;
  std::vector<geometry::Pose2> previous_T_keys_;
  std::size_t leg_ = 0;
  std::optional<geometry::Pose2> odom_T_key_;
  std::optional<double> switch_stamp_;
  Command at_switch_;
};

}  // namespace vsnav::navigation
