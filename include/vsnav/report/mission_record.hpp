#pragma once

// What a mission leaves for its report, tick by tick: the navigator's view of the tick (behaviour, command,
// λ, what it knows of the target) beside the simulator's ground truth (true pose, clearance). The writers of
// metrics.json, trajectory.csv, the plots, the video and report.html all read these records, so that every
// output of a run shows the same numbers.

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vsnav/geometry/pose2.hpp"

namespace vsnav::report {

/// What the navigator knows of its target in a tick.
enum class TargetState {
  unseen,     //!< not recognised yet
  tracked,    //!< seen and tracked in this image
  estimated,  //!< out of sight; a virtual target is estimated from the remembered plane and the motion
  lost,       //!< out of sight and not estimated (e.g. the `no-loss-handling` method)
};

/// Out of sight after it was seen: estimated or lost.
inline bool out_of_sight(TargetState state) { return state == TargetState::estimated || state == TargetState::lost; }

/// The name written in files: "unseen", "tracked", "estimated", "lost".
std::string_view target_state_name(TargetState state);
/// The state of a name target_state_name writes; throws InputError for another text.
TargetState parse_target_state(std::string_view name);

/// One tick of a mission.
struct MissionTick {
  double t = 0.0;                                //!< [s] time since the start
  geometry::Pose2 world_T_robot;                 //!< [m, m, rad] true pose
  geometry::Pose2 world_T_robot_estimated;       //!< [m, m, rad] the navigator's estimate, started at the true start
  double v = 0.0;                                //!< [m/s] commanded forward speed υ
  double omega = 0.0;                            //!< [rad/s] commanded turn rate ω
  std::string behavior;                          //!< the active behaviour's name
  double lambda = 0.0;                           //!< [1] weight of the avoidance task in the blend (THESIS §5)
  double visual_error_px = std::numeric_limits<double>::quiet_NaN();  //!< [px] RMS distance of the target's
                                                                      //!< corners to the reference's; NaN: none
  TargetState target = TargetState::unseen;      //!< what is known of the target
  double clearance = 0.0;                        //!< [m] true gap from the robot's footprint to the nearest surface
  /// The navigator found its leading edge, in the direction it moves, where the laser had not looked
  /// (TickReport::leading_edge_unseen; not in trajectory.csv)
  bool leading_edge_unseen = false;
  std::size_t leg = 0;  //!< the route's key view driven to (TickReport::leg; 0 for a mission to one goal)
  /// [m] true gap from the robot's footprint to the nearest person walking (World::people); none without people
  std::optional<double> people_clearance;
  bool yielding = false;  //!< the navigator slowed or stood for a moving obstacle (TickReport::yielding)
};

/// What the map shows of the navigator's mind at a key instant (a change of behaviour), put in the world frame
/// with the true pose: the obstacle boundaries it modelled and where it believed the goal was — the pose from
/// which the reference image was taken, i.e. the virtual target it servoed on while the target was lost.
struct MissionSnapshot {
  double t = 0.0;                                      //!< [s]
  std::string behavior;                                //!< the behaviour that starts at t
  geometry::Pose2 world_T_robot;                       //!< [m, m, rad] the true pose then
  std::vector<std::vector<Eigen::Vector2d>> boundaries;  //!< [m] each obstacle's B-spline, sampled
  std::optional<geometry::Pose2> world_T_goal_estimated;  //!< [m, m, rad] the goal as the navigator estimated it
};

/// A moving obstacle as the navigator tracked it (TickReport::tracks), for the map: put in the world frame with the
/// true pose, tick by tick while it was classified moving.
struct TrackPath {
  int id = 0;                                               //!< the track's id
  std::vector<Eigen::Vector2d> points;                      //!< [m] world frame
  Eigen::Vector2d last_velocity = Eigen::Vector2d::Zero();  //!< [m/s] world frame, at its last point
};

/// A person who stood in the robot's way (a `person` fault): where, how big and when, for the map.
struct PersonOnMap {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  //!< [m] world frame
  double radius = 0.0;                               //!< [m]
  double from_s = 0.0;                               //!< [s] the first tick they stood there
  std::optional<double> to_s;                        //!< [s] the last tick they stood there; none: until the end
};

}  // namespace vsnav::report
