#pragma once

// People who walk (issue #23): a walker follows a path of waypoints at a steady speed, from a start time on,
// pausing at its waypoints. Its motion is a function of time alone, so a scenario replays it exactly.

#include <Eigen/Core>
#include <vector>

namespace vsnav::sim {

/// A person walking a polyline of waypoints. Before `start_s` and after its last waypoint it stands (at the first
/// and at the last one); it stands `pause_s[k]` at waypoint k on the way; with `repeat` it walks the path back from
/// the last waypoint, then forth again, for ever.
struct Walker {
  double radius = 0.25;               //!< [m] of the body (shoulders), in (0, 0.5]
  double height = 1.75;               //!< [m], > 0
  double speed = 1.1;                 //!< [m/s] walking speed, in (0, 3]
  double start_s = 0.0;               //!< [s] when it sets off, ≥ 0
  std::vector<Eigen::Vector2d> path;  //!< [m] waypoints on the floor, one or more (one: a person standing)
  std::vector<double> pause_s;        //!< [s] the stand at each waypoint (empty: none), ≥ 0 each
  bool repeat = false;                //!< back and forth along the path instead of standing at its end
  /// Looks where it walks: it waits while the robot stands in its way (sim::Pedestrians); false: it walks its path
  /// whatever is in it, into the robot too (someone looking at a phone)
  bool attentive = false;
};

/// Where a walker is and how it moves at one time.
struct WalkerState {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  //!< [m] centre of the body
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  //!< [m/s]
};

/// The walker at time `t` [s] (from the mission's start). Throws InputError for a walker without a waypoint, a
/// speed that is not > 0 or a `pause_s` that has neither none nor one entry per waypoint.
WalkerState walker_state(const Walker& walker, double t);

}  // namespace vsnav::sim
