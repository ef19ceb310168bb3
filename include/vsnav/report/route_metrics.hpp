#pragma once

// A route's numbers in metrics.json (DESIGN.md: `legs`, `legs_completed`, `stops_between_legs`,
// `stops_at_final_goal` and a record per leg), computed from the mission's ticks (MissionTick::leg) and the key
// views' true poses.

#include <span>
#include <vector>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/report/mission_record.hpp"

namespace vsnav::report {

/// One leg: the drive to one key view.
struct LegRecord {
  double time_s = 0.0;         //!< [s] from the leg's first tick to the next leg's (or the run's end)
  double path_length_m = 0.0;  //!< [m] true path driven on it
  double lost_s = 0.0;         //!< [s] with its landmark out of sight (estimated or lost: out_of_sight)
  /// [m] true distance from the key view's pose at the switch to the next leg (for the last leg: at the run's end)
  double switch_error_m = 0.0;
};

struct RouteMetrics {
  int legs = 0;                //!< [1] key views of the route
  int legs_completed = 0;      //!< [1] key views passed, and the last one when the robot stopped at it
  /// [1] times the robot stood (|υ| < 0.02 m/s for more than 0.5 s), bar the final stop and those at the final goal
  int stops_between_legs = 0;
  /// [1] the stands that began on the last leg within 1 m of its key view: the docking's manoeuvre at the final goal
  int stops_at_final_goal = 0;
  std::vector<LegRecord> leg_records;  //!< one per leg begun, in order
};

/// The route's metrics from the ticks (in time order, at least one) and the key views' true poses (two or more);
/// `reached`: the mission ended stopped at the last key view. Throws InputError for no ticks, fewer than two key
/// views, or a tick on a leg the route does not have.
RouteMetrics compute_route_metrics(std::span<const MissionTick> ticks, std::span<const geometry::Pose2> world_T_keys,
                                   bool reached);

}  // namespace vsnav::report
