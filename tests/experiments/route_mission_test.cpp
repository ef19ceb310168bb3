// Issue #22's short closed-loop routes, three noise seeds each. scenarios/route_two_rooms.yaml: a sign by a door,
// then through the door and round a bin to the poster of the second room, not in view at the first key view.
// scenarios/route_turn_back.yaml: the second landmark 180° behind the robot at the first key view, a bin on the way
// back. scenarios/route_corridor.yaml: four key views along a corridor, round a cabinet and into its third room.
// The robot passes the first key view without standing, finds the second landmark where the taught pose puts it,
// and docks at the goal within the final accuracy of a single mission, keeping the margin. tests/data/route_83.yaml:
// going round a box through a passage narrower than 2 d0, the robot slides along the margin instead of standing.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "vsnav/experiments/mission.hpp"
#include "vsnav/experiments/mission_recorder.hpp"
#include "vsnav/sim/scenario.hpp"

namespace {

using vsnav::experiments::MissionResult;

struct RouteRun {
  vsnav::experiments::MissionOutcome outcome;
  std::optional<double> switch_time;   // [s] the first tick on the second leg
  double nearest_first_key = 1e9;      // [m] true distance to the first key view's pose before the switch
  double slowest_near_switch = 1e9;    // [m/s] the least |υ| commanded within 1 s of the switch
  double longest_stand_near_switch = 0.0;  // [s] the longest |υ| < 0.02 m/s within 3 s of the switch
  double least_clearance = 1e9;        // [m]
  bool collided = false;
  std::size_t last_leg = 0;
  std::size_t legs = 0;  // key views of the route
};

RouteRun run_route(const char* file, std::uint64_t seed) {
  const vsnav::sim::Scenario scenario = vsnav::sim::load_scenario(std::filesystem::path(VSNAV_SCENARIOS_DIR) / file);
  const Eigen::Vector2d first_key = scenario.mission.route.front().goal.translation();
  RouteRun run;
  run.legs = scenario.mission.route.size();
  std::vector<std::pair<double, double>> speeds;  // (t, |υ|)
  run.outcome = vsnav::experiments::run_mission(
      scenario, seed, vsnav::experiments::navigator_config_for(scenario),
      [&](const vsnav::navigation::TickReport& report, const vsnav::sim::GroundTruth& truth,
          const vsnav::navigation::SensorFrame&) {
        if (report.leg == 1 && !run.switch_time) {
          run.switch_time = report.stamp;
        }
        if (report.leg == 0) {
          run.nearest_first_key = std::min(run.nearest_first_key, (truth.world_T_robot.translation() - first_key).norm());
        }
        speeds.emplace_back(report.stamp, std::abs(report.command.linear));
        run.least_clearance = std::min(run.least_clearance, truth.clearance);
        run.collided = run.collided || truth.collided;
        run.last_leg = report.leg;
      });
  if (run.switch_time) {
    std::optional<double> stand_since;
    for (const auto& [t, speed] : speeds) {
      if (std::abs(t - *run.switch_time) <= 1.0) {
        run.slowest_near_switch = std::min(run.slowest_near_switch, speed);
      }
      if (std::abs(t - *run.switch_time) <= 3.0 && speed < 0.02) {
        stand_since = stand_since.value_or(t);
        run.longest_stand_near_switch = std::max(run.longest_stand_near_switch, t - *stand_since);
      } else {
        stand_since.reset();
      }
    }
  }
  return run;
}

struct RouteCase {
  const char* file;
  std::uint64_t seed;
  bool reverses_at_switch;  // the next landmark behind: the robot backs out of the key view, through υ = 0
};

class RouteMission : public testing::TestWithParam<RouteCase> {};

TEST_P(RouteMission, PassesTheFirstKeyViewWithoutStoppingAndDocksAtTheGoal) {
  const RouteRun run = run_route(GetParam().file, GetParam().seed);
  EXPECT_EQ(run.outcome.result, MissionResult::success) << run.outcome.reason;
  EXPECT_FALSE(run.collided);
  EXPECT_GE(run.least_clearance, 0.10);  // safety.min_clearance
  ASSERT_TRUE(run.switch_time.has_value());
  EXPECT_EQ(run.last_leg + 1, run.legs);
  // route.pass_tolerance (0.25 m) holds on the estimated pose, within a few centimetres of the true one.
  EXPECT_LT(run.nearest_first_key, 0.28);
  // [m/s] no stop at the switch (a stop is under 0.02 m/s): the goal-reaching law slows into the key view it
  // drives to, to about 0.07 m/s where the pass comes.
  if (!GetParam().reverses_at_switch) {
    EXPECT_GT(run.slowest_near_switch, 0.05);
  }
  EXPECT_LT(run.longest_stand_near_switch, 0.5);  // a stop between legs is a stand of more than 0.5 s
  EXPECT_LT(run.outcome.final_position_error_m, 0.03);
}

INSTANTIATE_TEST_SUITE_P(RouteScenarios, RouteMission,
                         testing::Values(RouteCase{"route_two_rooms.yaml", 1, false},
                                         RouteCase{"route_two_rooms.yaml", 2, false},
                                         RouteCase{"route_two_rooms.yaml", 3, false},
                                         RouteCase{"route_turn_back.yaml", 1, true},
                                         RouteCase{"route_turn_back.yaml", 2, true},
                                         RouteCase{"route_turn_back.yaml", 3, true},
                                         RouteCase{"route_corridor.yaml", 1, false},
                                         RouteCase{"route_corridor.yaml", 2, false},
                                         RouteCase{"route_corridor.yaml", 3, false}),
                         [](const testing::TestParamInfo<RouteCase>& tested) {
                           const std::string file = tested.param.file;
                           return file.substr(0, file.find('.')) + "_seed" + std::to_string(tested.param.seed);
                         });

// tests/data/route_83.yaml with seed 83 and `avoidance.margin_slide_band` set to `band` [m]: its metrics.
vsnav::report::MissionMetrics run_route_83(double band) {
  const vsnav::sim::Scenario scenario =
      vsnav::sim::load_scenario(std::filesystem::path(VSNAV_TEST_DATA_DIR) / "route_83.yaml");
  vsnav::navigation::NavigatorConfig config = vsnav::experiments::navigator_config_for(scenario);
  config.avoidance.margin_slide_band = band;
  vsnav::experiments::MissionRecorder recorder(scenario, {});
  const vsnav::experiments::MissionOutcome outcome = vsnav::experiments::run_mission(
      scenario, 83, config,
      [&](const vsnav::navigation::TickReport& report, const vsnav::sim::GroundTruth& truth,
          const vsnav::navigation::SensorFrame& frame) { recorder.observe(report, truth, frame); });
  return recorder.finish(outcome, 83, "full");
}

TEST(RouteMission, InAPassageNarrowerThanTwoEnvelopesTheRobotSlidesAlongTheMarginInsteadOfStanding) {
  // Over the box, 0.9 m below the wall, the robot follows the passage's middle and comes to the margin still
  // turning towards the box: the guard turns it out as fast as the law turns it in. Sliding along the margin it
  // goes on and reaches the goal in 62 s; without, it stood 6 times, turned back and went under the box (108 s).
  const vsnav::report::MissionMetrics sliding = run_route_83(0.03);
  EXPECT_TRUE(sliding.success) << sliding.failure_reason;
  EXPECT_FALSE(sliding.collided);
  EXPECT_GE(sliding.min_clearance_m, 0.10);  // safety.min_clearance
  ASSERT_TRUE(sliding.route.has_value());
  EXPECT_EQ(sliding.route->stops_between_legs, 0);
  const vsnav::report::MissionMetrics standing = run_route_83(0.0);
  ASSERT_TRUE(standing.route.has_value());
  EXPECT_GE(standing.route->stops_between_legs, 2);
  EXPECT_GT(standing.duration_s, sliding.duration_s + 20.0);
}

}  // namespace
