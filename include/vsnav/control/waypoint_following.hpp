#pragma once

// A plain path follower for a route's teach drive (the simulator's stand-in for a person at the joystick):
// pure pursuit of a look-ahead point on the polyline through the waypoints, a turn in place where the path
// turns back or sharply; at a waypoint with a heading (and at the last) a slow-down onto it, then a turn in
// place to that heading (a person stopping to look).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/geometry/unicycle_velocity.hpp"

namespace vsnav::control {

struct Waypoint {
  Eigen::Vector2d position;       //!< [m]
  std::optional<double> heading;  //!< [rad] stop here and turn to it; nothing: drive through (the last: stop)
};

struct WaypointFollowingParams {
  double speed = 0.3;                //!< [m/s] cruise speed, > 0
  double lookahead = 0.4;            //!< [m] distance along the path to the pursued point, > 0
  double turn_in_place_angle = 0.8;  //!< [rad] a pursued point farther off the heading is turned to in place, in (0, π]
  double turn_gain = 1.5;            //!< [1/s] turn rate in place per radian of heading error, > 0
  double max_turn_rate = 0.6;        //!< [rad/s] bound on the turn rate, > 0
  double slowdown_distance = 0.5;    //!< [m] the speed falls in proportion over this before the last waypoint, > 0
  double min_speed = 0.03;           //!< [m/s] the slow-down's floor, so that the last waypoint is reached, > 0
  double corner_radius = 0.15;       //!< [m] a waypoint without heading this close is passed, > 0
  double position_tolerance = 0.02;  //!< [m] a waypoint to stop at is reached within this, > 0
  double heading_tolerance = 0.005;  //!< [rad] a waypoint's heading is reached within this, > 0
};

/// Throws ConfigError naming the first field out of range; `key_path` prefixes the names.
void validate(const WaypointFollowingParams& params, const std::string& key_path = "waypoint_following");

/// State: how far along the path the robot has come (a path may pass the same place twice, going and coming back).
/// The pursued point stays on the current segment: a path that turns back is not cut short.
class WaypointFollower {
 public:
  /// `waypoints`: the path from the robot's start (the first), two or more. Throws InputError for fewer or a
  /// non-finite value, ConfigError for params.
  WaypointFollower(std::vector<Waypoint> waypoints, const WaypointFollowingParams& params = {});

  /// The velocity for the robot at `world_T_robot`; zero once finished.
  geometry::UnicycleVelocity command(const geometry::Pose2& world_T_robot);

  /// At the last waypoint, turned to its heading.
  bool finished() const { return finished_; }

 private:
  // The waypoint driven to: the end of the current segment.
  const Waypoint& target() const { return waypoints_[segment_ + 1]; }
  bool stops_at_target() const { return target().heading || segment_ + 2 == waypoints_.size(); }
  // The next segment, or finished after the last.
  void next_segment();
  // The point `lookahead` along the current segment from the robot's projection on it, at most its end.
  Eigen::Vector2d pursued_point(const Eigen::Vector2d& position) const;

  std::vector<Waypoint> waypoints_;
  WaypointFollowingParams params_;
  std::size_t segment_ = 0;  // waypoints_[segment_] → waypoints_[segment_ + 1]
  bool turning_ = false;     // at the target, turning to its heading
  bool finished_ = false;
};

}  // namespace vsnav::control
