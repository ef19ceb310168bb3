#pragma once

// metrics.json: a mission's outcome in numbers (DESIGN.md's keys, which tools outside vsnav read), computed
// from its ticks so that it always agrees with trajectory.csv.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/report/mission_record.hpp"
#include "vsnav/report/route_metrics.hpp"

namespace vsnav::report {

/// A change of behaviour: `name` starts at `t`.
struct BehaviorChange {
  double t = 0.0;    //!< [s]
  std::string name;  //!< the behaviour that starts
};

/// A mission among people walking (issue #23; DESIGN.md's people keys). A mission ends at its first contact: each
/// count is 0 or 1.
struct PeopleMetrics {
  /// [1] the contact came while the robot moved towards what it touched faster than 0.05 m/s (a wall, an obstacle or
  /// a person)
  int collisions_robot_moving = 0;
  int collisions_while_stopped = 0;  //!< [1] a person walked into the robot standing (or moving away)
  double min_clearance_people_m = 0.0;  //!< [m] least gap between the robot's footprint and a person
  double time_yielding_s = 0.0;         //!< [s] time the robot slowed or stood for a moving obstacle
};

struct MissionMetrics {
  bool success = false;                 //!< the robot stopped at the goal within the tolerances, without collision
  bool collided = false;                //!< it touched a wall or an obstacle
  double min_clearance_m = 0.0;         //!< [m] least gap between its footprint and any surface
  double final_position_error_m = 0.0;  //!< [m] distance of the final position from the goal's
  double final_heading_error_deg = 0.0; //!< [deg] |final heading − goal heading|, in [0, 180]
  double duration_s = 0.0;              //!< [s] simulated time from start to the end of the run
  double path_length_m = 0.0;           //!< [m] length of the true path
  double target_lost_s = 0.0;           //!< [s] time with the target out of sight after it was first seen
  int reacquisitions = 0;               //!< [1] times the target was tracked again after a loss
  int stops_for_recognition = 0;        //!< [1] times the robot stopped to recognise the target again
  std::vector<BehaviorChange> behaviors;  //!< every change of behaviour, the first one at t = 0
  std::uint64_t seed = 0;               //!< seed of the run's random streams
  std::string version;                  //!< vsnav version that produced it
  // Beyond DESIGN.md's keys:
  double real_time_factor = 0.0;        //!< [1] simulated time / wall-clock time of the run
  std::string method;                   //!< navigation method (`full`, `no-avoidance`, ...)
  std::string scenario;                 //!< scenario name
  std::string failure_reason;           //!< empty on success; else why the mission failed
  std::optional<double> shortest_path_m;    //!< [m] shortest collision-free path from start to goal (a route: through its key views)
  std::optional<double> path_length_ratio;  //!< [1] path_length_m / shortest_path_m
  int stereo_fallbacks = 0;             //!< [1] stereo pairs the visual odometry could not measure (wheels instead)
  /// [m] true distance driven while the navigator found its leading edge where the laser had not looked
  double blind_motion_m = 0.0;
  /// The run did not end by itself (a signal, an error in a later step, or it is still running): the metrics
  /// cover its ticks so far and failure_reason says what stopped it.
  bool interrupted = false;
  std::optional<RouteMetrics> route;  //!< a route's: `legs`, `legs_completed`, `stops_between_legs`, `leg_records`
  std::optional<PeopleMetrics> people;  //!< a scenario with people walking: their keys
};

/// How the run ended, as the mission loop tells it (the ticks alone cannot say it).
struct MissionVerdict {
  bool success = false;
  bool collided = false;
  std::string failure_reason;      //!< empty on success
  int stops_for_recognition = 0;   //!< [1]
  int stereo_fallbacks = 0;        //!< [1] ticks on wheel odometry because stereo VO failed (0 without stereo)
  bool interrupted = false;        //!< the run did not end by itself (failure_reason says what stopped it)
  /// [m/s] how fast the robot moved towards what it touched, for a collision (sim::Contact::approach_speed)
  double contact_approach_speed = 0.0;
};

/// [m/s] a robot moving towards what it touched faster than this collided while moving (issue #23).
inline constexpr double kMovingTowardsSpeed = 0.05;

/// The metrics of a run from its ticks (in time order, at least one), the goal, and how it ended. The
/// shortest path, seed, method, scenario and real-time factor are the caller's to fill in (`version` is this
/// build's). Throws InputError for no ticks.
MissionMetrics compute_mission_metrics(std::span<const MissionTick> ticks, const geometry::Pose2& world_T_goal,
                                       const MissionVerdict& verdict);

/// The metrics as the text of metrics.json (2-space indented; absent optional values are null).
std::string mission_metrics_json(const MissionMetrics& metrics);

/// The metrics from the text of metrics.json; throws InputError naming the key that is missing or mistyped.
MissionMetrics parse_mission_metrics(const std::string& json_text);

/// Writes metrics.json, whole or not at all (a temporary file renamed over it), so that a reader never sees half
/// of one; throws InputError when `path` cannot be written.
void write_mission_metrics(const MissionMetrics& metrics, const std::filesystem::path& path);

/// Reads metrics.json; throws InputError (naming the file) when it cannot be read or parsed.
MissionMetrics read_mission_metrics(const std::filesystem::path& path);

}  // namespace vsnav::report
