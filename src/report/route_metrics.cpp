#include "vsnav/report/route_metrics.hpp"

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>

#include "vsnav/error.hpp"

namespace vsnav::report {

namespace {

// A stop: |υ| under this [m/s] for longer than kStopDuration [s] (DESIGN.md's stops_between_legs).
constexpr double kStopSpeed = 0.02;
constexpr double kStopDuration = 0.5;

// [m] a stop that begins on the last leg this close to its key view is the docking at the final goal, not a stop
// between legs: the final approach's back-and-forth manoeuvre and its turn to the goal heading stand there, within
// its corridor (staging_distance + 2 staging_radius = 0.9 m by default, control/final_approach.hpp).
constexpr double kFinalGoalReach = 1.0;

// The times the robot stood for longer than kStopDuration, between legs and at the final goal (`final_key`, the
// last key view's position); the stand at the end of the run is left out when it is the final stop at the goal.
void count_stops(std::span<const MissionTick> ticks, bool reached, std::size_t last_leg,
                 const Eigen::Vector2d& final_key, RouteMetrics& metrics) {
  std::optional<std::size_t> standing_since;  // the first tick of the stand
  const auto count = [&](std::size_t first) {
    const MissionTick& tick = ticks[first];
    const bool at_final_goal =
        tick.leg == last_leg && (tick.world_T_robot.translation() - final_key).norm() < kFinalGoalReach;
    ++(at_final_goal ? metrics.stops_at_final_goal : metrics.stops_between_legs);
  };
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    if (std::abs(ticks[i].v) < kStopSpeed) {
      standing_since = standing_since.value_or(i);
      continue;
    }
    if (standing_since && ticks[i].t - ticks[*standing_since].t > kStopDuration) {
      count(*standing_since);
    }
    standing_since.reset();
  }
  if (standing_since && ticks.back().t - ticks[*standing_since].t > kStopDuration && !reached) {
    count(*standing_since);
  }
}

}  // namespace

RouteMetrics compute_route_metrics(std::span<const MissionTick> ticks, std::span<const geometry::Pose2> world_T_keys,
                                   bool reached) {
  if (ticks.empty()) {
    throw InputError("compute_route_metrics: a mission needs at least one tick");
  }
  if (world_T_keys.size() < 2) {
    throw InputError("compute_route_metrics: a route has two key views or more (got " +
                     std::to_string(world_T_keys.size()) + ")");
  }
  RouteMetrics metrics;
  metrics.legs = static_cast<int>(world_T_keys.size());
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    const MissionTick& tick = ticks[i];
    if (tick.leg >= world_T_keys.size()) {
      throw InputError("compute_route_metrics: a tick on leg " + std::to_string(tick.leg) + " of a route of " +
                       std::to_string(world_T_keys.size()) + " key views");
    }
    while (metrics.leg_records.size() <= tick.leg) {
      metrics.leg_records.emplace_back();
    }
    if (i > 0) {
      const MissionTick& previous = ticks[i - 1];
      LegRecord& leg = metrics.leg_records[previous.leg];  // a tick's state holds until the next one
      leg.time_s += tick.t - previous.t;
      leg.path_length_m += (tick.world_T_robot.translation() - previous.world_T_robot.translation()).norm();
      if (out_of_sight(previous.target)) {
        leg.lost_s += tick.t - previous.t;
      }
      if (tick.leg != previous.leg) {
        leg.switch_error_m = (tick.world_T_robot.translation() - world_T_keys[previous.leg].translation()).norm();
      }
    }
  }
  const MissionTick& last = ticks.back();
  metrics.leg_records[last.leg].switch_error_m =
      (last.world_T_robot.translation() - world_T_keys[last.leg].translation()).norm();
  metrics.legs_completed = static_cast<int>(last.leg) + (reached ? 1 : 0);
  count_stops(ticks, reached, world_T_keys.size() - 1, world_T_keys.back().translation(), metrics);
  return metrics;
}

}  // namespace vsnav::report
