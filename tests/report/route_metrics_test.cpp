#include "vsnav/report/route_metrics.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "vsnav/error.hpp"
#include "vsnav/report/mission_metrics.hpp"

namespace vsnav::report {
namespace {

// Key views at x = 2 and x = 4 on the x axis.
const std::vector<geometry::Pose2> kKeys{{2.0, 0.0, 0.0}, {4.0, 0.0, 0.0}};

// A drive along the x axis, a tick every 0.1 s at 0.2 m/s: leg 0 up to x = 1.9, then leg 1; standing still
// (υ = 0) for the ticks in [stand_from, stand_to) s, moving the same distance per tick otherwise.
std::vector<MissionTick> drive(double stand_from, double stand_to, double end = 10.0) {
  std::vector<MissionTick> ticks;
  double x = 0.0;
  for (int k = 0; 0.1 * k <= end + 1e-9; ++k) {
    MissionTick tick;
    tick.t = 0.1 * k;
    const bool standing = tick.t >= stand_from - 1e-9 && tick.t < stand_to - 1e-9;
    tick.v = standing ? 0.0 : 0.2;
    tick.world_T_robot = {x, 0.0, 0.0};
    tick.leg = x < 1.9 - 1e-9 ? 0 : 1;
    tick.target = tick.t >= 4.0 && tick.t < 5.0 ? TargetState::estimated : TargetState::tracked;
    ticks.push_back(tick);
    x += standing ? 0.0 : 0.02;
  }
  return ticks;
}

TEST(RouteMetrics, EachLegHasItsTimePathLostTimeAndTheErrorAtTheSwitch) {
  const RouteMetrics m = compute_route_metrics(drive(100.0, 100.0), kKeys, true);
  EXPECT_EQ(m.legs, 2);
  EXPECT_EQ(m.legs_completed, 2);
  ASSERT_EQ(m.leg_records.size(), 2u);
  EXPECT_NEAR(m.leg_records[0].time_s, 9.5, 1e-9);  // x = 1.9 at t = 9.5 s
  EXPECT_NEAR(m.leg_records[0].path_length_m, 1.9, 1e-9);
  EXPECT_NEAR(m.leg_records[0].lost_s, 1.0, 1e-9);  // estimated from t = 4 s to t = 5 s
  EXPECT_NEAR(m.leg_records[0].switch_error_m, 0.1, 1e-9);  // switched 0.1 m before the key view
  EXPECT_NEAR(m.leg_records[1].time_s, 0.5, 1e-9);
  EXPECT_NEAR(m.leg_records[1].switch_error_m, 2.0, 1e-9);  // the run ends at x = 2.0, 2 m short of the goal
}

TEST(RouteMetrics, AStopIsAStandOfMoreThanHalfASecondButNotTheFinalOne) {
  EXPECT_EQ(compute_route_metrics(drive(3.0, 3.4), kKeys, false).stops_between_legs, 0);  // 0.4 s
  EXPECT_EQ(compute_route_metrics(drive(3.0, 3.7), kKeys, false).stops_between_legs, 1);  // 0.7 s
  // Standing at the end: the final stop when the goal is reached, else one more stop.
  EXPECT_EQ(compute_route_metrics(drive(9.0, 11.0), kKeys, true).stops_between_legs, 0);
  EXPECT_EQ(compute_route_metrics(drive(9.0, 11.0), kKeys, false).stops_between_legs, 1);
}

TEST(RouteMetrics, AStandOnTheLastLegWithinAMetreOfItsKeyViewIsAStopAtTheFinalGoal) {
  const RouteMetrics near = compute_route_metrics(drive(17.0, 17.7, 20.0), kKeys, false);  // x = 3.4: 0.6 m short
  EXPECT_EQ(near.stops_between_legs, 0);
  EXPECT_EQ(near.stops_at_final_goal, 1);
  const RouteMetrics far = compute_route_metrics(drive(12.0, 12.7, 20.0), kKeys, false);  // x = 2.4: 1.6 m short
  EXPECT_EQ(far.stops_between_legs, 1);
  EXPECT_EQ(far.stops_at_final_goal, 0);
}

TEST(RouteMetrics, LegsCompletedCountTheLastOnlyWhenReached) {
  EXPECT_EQ(compute_route_metrics(drive(100.0, 100.0), kKeys, false).legs_completed, 1);
  EXPECT_EQ(compute_route_metrics(drive(100.0, 100.0, 5.0), kKeys, false).legs_completed, 0);
}

TEST(RouteMetrics, AreWrittenToMetricsJsonAndReadBack) {
  MissionMetrics metrics;
  metrics.route = compute_route_metrics(drive(3.0, 3.7, 11.0), kKeys, true);
  metrics.route->stops_at_final_goal = 2;
  const MissionMetrics read = parse_mission_metrics(mission_metrics_json(metrics));
  ASSERT_TRUE(read.route.has_value());
  EXPECT_EQ(read.route->legs, 2);
  EXPECT_EQ(read.route->stops_between_legs, 1);
  EXPECT_EQ(read.route->stops_at_final_goal, 2);
  ASSERT_EQ(read.route->leg_records.size(), 2u);
  EXPECT_EQ(read.route->leg_records[0].switch_error_m, metrics.route->leg_records[0].switch_error_m);
  EXPECT_FALSE(parse_mission_metrics(mission_metrics_json(MissionMetrics{})).route.has_value());
  EXPECT_EQ(mission_metrics_json(MissionMetrics{}).find("legs"), std::string::npos);  // a mission to one goal
}

TEST(RouteMetrics, RefuseWhatIsNotARoute) {
  EXPECT_THROW(compute_route_metrics({}, kKeys, true), InputError);
  EXPECT_THROW(compute_route_metrics(drive(100.0, 100.0), std::vector<geometry::Pose2>{{2.0, 0.0, 0.0}}, true),
               InputError);
}

}  // namespace
}  // namespace vsnav::report
