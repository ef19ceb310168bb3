#include "vsnav/report/route_metrics.hpp"

#include <cmath>
#include <optional>
#include <string>

#include "vsnav/error.hpp"

namespace vsnav::report {

namespace {

// A stop: |υ| under this [m/s] for longer than kStopDuration [s] (DESIGN.md's stops_between_legs).
constexpr double kStopSpeed = 0.02;
constexpr double kStopDuration = 0.5;

// The times the robot stood for longer than kStopDuration; the stand at the end of the run is left out when it
// is the final stop at the goal.
int count_stops(std::span<const MissionTick> ticks, bool reached) {
  int stops = 0;
  std::optional<double> standing_since;
  for (const MissionTick& tick : ticks) {
    if (std::abs(tick.v) < kStopSpeed) {
      standing_since = standing_since.value_or(tick.t);
      continue;
    }
    if (standing_since && tick.t - *standing_since > kStopDuration) {
      ++stops;
    }
    standing_since.reset();
  }
  if (standing_since && ticks.back().t - *standing_since > kStopDuration && !reached) {
    ++stops;
  }
  return stops;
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
  metrics.stops_between_legs = count_stops(ticks, reached);
  return metrics;
}

}  // namespace vsnav::report
