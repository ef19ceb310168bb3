#pragma once

// Everything the navigator used and decided in one tick (DESIGN.md: logs, plots, videos and ROS markers show
// exactly what the controller used).

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "vsnav/geometry/path_error.hpp"
#include "vsnav/geometry/pose2.hpp"
#include "vsnav/navigation/sensor_frame.hpp"
#include "vsnav/vision/poster_quad.hpp"

namespace vsnav::navigation {

/// The behaviours of THESIS §7, and what a real robot also needs.
enum class Behavior {
  recognize,    //!< standing still while the detector looks for the target (first tick; no-loss-handling after a loss)
  search,       //!< the target was never seen: turning in place while the detector looks for it
  goal_driven,  //!< visual servoing towards the goal (on the tracked target, or on the virtual one)
  avoid,        //!< going round the dangerous obstacle, the target in view
  estimate,     //!< going round the dangerous obstacle, the target lost: visual data estimation
  reacquire,    //!< turning on the spot (or on a free arc) towards the estimated target after an avoidance
  stop,         //!< the goal is reached (final)
  failed,       //!< the mission cannot go on (final): see Navigator::failure_reason()
  safe_stop,    //!< laser data stale or missing: zero velocity until it comes back
};

/// "recognize", "search", "goal-driven", "avoid", "estimate", "re-acquire", "stop", "failed", "safe-stop".
std::string_view to_string(Behavior behavior);

/// Where the target of this tick comes from.
enum class TargetState {
  visible,    //!< tracked in this tick's image
  estimated,  //!< lost, and estimated from the memory of it and the motion since (the virtual target)
  absent,     //!< neither: never seen, or lost without an estimate
};

/// "visible", "estimated", "absent".
std::string_view to_string(TargetState state);

/// The first contact that motion prediction finds (THESIS §4 step 4).
struct PredictedCollision {
  double time = 0.0;                                //!< [s] ahead of the tick
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  //!< [m] the obstacle point touched, robot frame at the tick
  std::size_t obstacle = 0;                         //!< index into TickReport::obstacle_boundaries
};

/// A tracked obstacle as the tick reports it (laser::ObstacleTracker).
struct TrackedObstacle {
  int id = 0;                                          //!< the track's id, unique for the mission
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  //!< [m] its centre, robot frame at the tick
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  //!< [m/s] in the robot frame's axes
  bool moving = false;                                 //!< classified moving
  double radius = 0.0;                                 //!< [m] its body's, as its returns show it
};

struct TickReport {
  double stamp = 0.0;            //!< [s] of the frame
  Command command;               //!< what the base is asked to do
  Behavior behavior = Behavior::recognize;
  std::size_t leg = 0;           //!< the index of the route's key view driven to (0 for a mission to one goal)
  double lambda = 0.0;           //!< [1] λ of q̇ = (1 − λ) q̇_go + λ q̇_co (eq. 2.12)
  Command goal_command;          //!< q̇_go, the goal task's command (before blending)
  Command avoidance_command;     //!< q̇_co, the avoidance command (zero when not avoiding)
  /// (δ, α, χ) on the envelope ξ₀ of the avoided obstacle, in the sense of circumnavigation (eq. 2.10).
  std::optional<geometry::PathError> path_error;
  std::optional<double> obstacle_distance;  //!< [m] |δ_obs| to the avoided obstacle's boundary
  std::optional<std::size_t> avoided_obstacle;  //!< index into obstacle_boundaries
  bool clockwise = false;        //!< the sense of the avoidance under way (obstacle on the right)

  TargetState target = TargetState::absent;
  std::optional<vision::Quad> visible_corners;  //!< [px] the tracked poster in this image
  /// [px] the virtual (estimated) poster in this image, possibly outside it; absent when a corner is behind
  /// the camera or nothing is estimated.
  std::optional<vision::Quad> virtual_corners;
  /// The target's corners on the unit sphere (TargetEstimate::bearings), current optical frame: tracked or
  /// virtual, defined behind the camera too; absent when nothing is estimated.
  std::optional<std::array<Eigen::Vector3d, 4>> target_bearings;
  double visual_error = 0.0;     //!< [1] ‖s − s*‖ over the four corners, normalized image units (0 when absent)
  bool detector_ran = false;     //!< the landmark detector ran on this tick's image
  bool stopped_for_recognition = false;  //!< this tick starts a stop of the moving robot to recognize its target
  bool reacquired = false;       //!< the target is tracked again in this tick after a loss

  std::optional<PredictedCollision> predicted_collision;  //!< under the goal task's controller
  /// De Boor control points of every obstacle's boundary B-spline (THESIS §4 step 7) [m], robot frame at the tick.
  std::vector<std::vector<Eigen::Vector2d>> obstacle_boundaries;
  /// The tracked obstacles (tracking.enabled), confirmed ones only: robot frame at the tick.
  std::vector<TrackedObstacle> tracks;
  /// The guard slowed the command (or stopped it) for a moving obstacle about to cross its way (tracking.yield_time),
  /// or stepped the robot out of the way of one that would walk into it (tracking.evade_time).
  bool yielding = false;
  bool laser_stale = false;      //!< no scan newer than the laser timeout, or the laser is frozen
  /// The last safety.frozen_scans scans had the same ranges bit for bit while the robot moved: a hung driver
  /// republishing its last scan with new stamps (laser_stale too).
  bool laser_frozen = false;
  /// The robot's leading edge, in the direction of the command it is executing, is where the laser has not looked
  /// (SeenSpace): metrics.json's `blind_motion_m` adds up the distance driven so.
  bool leading_edge_unseen = false;

  geometry::Pose2 odom_T_robot;  //!< the motion estimate used (odometry frame)
  /// Stereo visual odometry could not measure this tick's pair (no estimate, or an implausible one): the
  /// motion since the previous pair is the wheels'.
  bool stereo_fallback = false;
  /// The robot's pose relative to the goal as the navigator estimates it (goal frame: the robot at the goal).
  std::optional<geometry::Pose2> goal_T_robot;
  double plane_distance = 0.0;   //!< [m] d*, the poster plane's distance from the camera at the goal (estimated)
  bool plane_distance_measured = false;  //!< d* comes from odometry (THESIS §7), not the initial guess
};

/// Why the laser holds the robot on this tick (`laser_stale`), for status lines and failure reasons: the laser
/// is frozen, or no scan is newer than safety.laser_timeout; "" when the laser is fine.
std::string_view laser_stop_reason(const TickReport& tick);

}  // namespace vsnav::navigation
