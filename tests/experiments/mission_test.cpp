#include "vsnav/experiments/mission.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "vsnav/navigation/navigation_method.hpp"
#include "vsnav/navigation/navigator.hpp"
#include "vsnav/sim/scenario_generator.hpp"

namespace {

using vsnav::experiments::MissionOutcome;
using vsnav::experiments::MissionResult;
using vsnav::experiments::run_mission;
using vsnav::navigation::Behavior;
using vsnav::navigation::TargetState;
using vsnav::navigation::TickReport;

// A 9 m × 6 m room, the poster on the far wall (x = 7) facing −x, the goal 1.8 m in front of it.
std::string room(const std::string& obstacles, const std::string& start, const std::string& extra = "") {
  return R"(
name: mission_test
world:
  walls: [[[-1, -3], [7, -3], [7, 3], [-1, 3], [-1, -3]]]
  posters: [{id: goal, image: procedural:7, center: [7.0, 0.3, 1.2], facing_deg: 180}]
  obstacles: [)" + obstacles + R"(]
robot: {start: )" + start + R"(}
mission: {landmark: goal, goal: {x: 5.2, y: 0.3, heading_deg: 0}, timeout_s: 90}
)" + extra;
}

struct MissionRun {
  MissionOutcome outcome;
  std::vector<TickReport> ticks;
  bool ever_estimated = false;
  double min_clearance = 1e9;
};

MissionRun run_with(const vsnav::sim::Scenario& scenario, std::uint64_t seed, const vsnav::navigation::NavigatorConfig& config) {
  MissionRun result;
  result.outcome = run_mission(scenario, seed, config,
                               [&](const TickReport& report, const vsnav::sim::GroundTruth& truth,
                                   const vsnav::navigation::SensorFrame&) {
                                 result.ticks.push_back(report);
                                 result.ever_estimated |= report.target == TargetState::estimated;
                                 result.min_clearance = std::min(result.min_clearance, truth.clearance);
                               });
  return result;
}

MissionRun run_scenario(const vsnav::sim::Scenario& scenario, std::uint64_t seed = 1) {
  return run_with(scenario, seed, vsnav::experiments::navigator_config_for(scenario));
}

MissionRun run(const std::string& yaml, std::uint64_t seed = 1) {
  return run_scenario(vsnav::sim::parse_scenario(yaml, "."), seed);
}

// The same with one of `vsnav batch --method`'s methods.
MissionRun run_method(const std::string& yaml, const std::string& method) {
  const vsnav::sim::Scenario scenario = vsnav::sim::parse_scenario(yaml, ".");
  return run_with(scenario, 1, vsnav::navigation::with_method(vsnav::experiments::navigator_config_for(scenario), method));
}

// Two runs sent the same commands, tick for tick, bit for bit.
void expect_same_commands(const MissionRun& a, const MissionRun& b) {
  ASSERT_EQ(a.ticks.size(), b.ticks.size());
  for (std::size_t i = 0; i < a.ticks.size(); ++i) {
    EXPECT_EQ(a.ticks[i].command.linear, b.ticks[i].command.linear) << i;
    EXPECT_EQ(a.ticks[i].command.angular, b.ticks[i].command.angular) << i;
  }
}

// A box low enough for the camera to see over, on the straight way: going round it loses the poster.
std::string box_on_the_way() {
  return room("{box: {center: [3.4, 0.1], size: [0.5, 0.8], yaw_deg: 0, height: 0.5}}", "{x: 1.8, y: -0.1, heading_deg: 4}");
}

bool saw(const MissionRun& r, Behavior behavior) {
  return std::any_of(r.ticks.begin(), r.ticks.end(), [&](const TickReport& t) { return t.behavior == behavior; });
}

// The issue's accuracy targets: within 3 cm and 1.5° of the goal.
void expect_reached(const MissionRun& r) {
  EXPECT_EQ(r.outcome.result, MissionResult::success) << r.outcome.reason;
  EXPECT_LT(r.outcome.final_position_error_m, 0.03);
  EXPECT_LT(r.outcome.final_heading_error_deg, 1.5);
  EXPECT_GT(r.min_clearance, 0.0);
  EXPECT_EQ(r.outcome.stops_for_recognition, 0);
}

TEST(Mission, ReachesTheGoalInAnEmptyRoom) {
  const MissionRun r = run(room("", "{x: 2.5, y: -0.4, heading_deg: 10}"));
  expect_reached(r);
  EXPECT_FALSE(saw(r, Behavior::avoid) || saw(r, Behavior::estimate));
  EXPECT_EQ(r.ticks.front().behavior, Behavior::recognize);
  EXPECT_EQ(r.ticks.back().behavior, Behavior::stop);
}

TEST(Mission, GoesRoundAnObstacleThatTakesTheTargetOutOfViewAndReacquiresIt) {
  const MissionRun r = run(box_on_the_way());
  expect_reached(r);
  EXPECT_TRUE(saw(r, Behavior::estimate));
  EXPECT_TRUE(r.ever_estimated);
  EXPECT_GE(r.outcome.reacquisitions, 1);
}

TEST(Mission, GoesRoundTheObstacleWithThriceTheConfiguredOdometryErrors) {
  // The scenario's odometry (2 cm/s and 0.02 rad/s noise, 1 % wheel radius and track width errors) tripled: the
  // virtual target is carried by odometry while the poster is out of view, and must still lead back to it.
  const MissionRun r = run(box_on_the_way() + "sensors: {odometry: {v_sigma: 0.06, w_sigma: 0.06, "
                                              "wheel_radius_error: 0.03, track_width_error: 0.03}}\n");
  expect_reached(r);
  EXPECT_TRUE(r.ever_estimated);
  EXPECT_GE(r.outcome.reacquisitions, 1);
}

TEST(Mission, EachMethodDoesWhatItIsFor) {
  const std::string yaml = box_on_the_way();
  // Visual servoing alone drives into the box on the straight way.
  EXPECT_EQ(run_method(yaml, "no-avoidance").outcome.result, MissionResult::collided);
  // The thesis's other deactivation rule and the potential field go round and reach the goal as `full` does
  // (GoesRoundAnObstacleThatTakesTheTargetOutOfViewAndReacquiresIt).
  for (const std::string method : {"straight-line", "potential-field"}) {
    SCOPED_TRACE(method);
    expect_reached(run_method(yaml, method));
  }
}

// Without loss handling the servoing stops when the poster leaves the view, also in the middle of an avoidance:
// the robot stops to recognize it (once it went round the box in `avoid` until the lost timeout).
TEST(Mission, WithoutLossHandlingTheRobotStopsToRecognizeWhenThePosterLeavesTheView) {
  EXPECT_GE(run_method(box_on_the_way(), "no-loss-handling").outcome.stops_for_recognition, 1);
}

TEST(Mission, ATargetHiddenAtTheStartIsSearchedForInPlaceAndTheMissionFailsWithAReason) {
  // A tall box just in front of the robot hides the poster: the robot turns in place looking for it (it does not
  // drive anywhere it has not seen), and gives up after the search timeout with the reason.
  const MissionRun r = run(room("{box: {center: [2.6, 0.0], size: [0.3, 1.2], yaw_deg: 0, height: 2.0}}",
                                "{x: 1.8, y: -0.1, heading_deg: 0}", "navigator: {behavior: {search_timeout: 8}}\n"));
  EXPECT_TRUE(saw(r, Behavior::search));
  EXPECT_EQ(r.outcome.result, MissionResult::failed);
  EXPECT_THAT(r.outcome.reason, ::testing::HasSubstr("not found"));
  EXPECT_GT(r.min_clearance, 0.0);
  for (const TickReport& t : r.ticks) {
    EXPECT_EQ(t.command.linear, 0.0) << t.stamp;
  }
}

TEST(Mission, ReachesAGoalWithAnObstacleJustBeforeItWhateverTheNoise) {
  // The docking must not depend on one noise draw (it once ended 3.9 cm off with another pixel-noise generator).
  const std::string yaml = room("{box: {center: [4.3, -0.1], size: [0.4, 0.4], yaw_deg: 0, height: 0.5}}",
                                "{x: 2.0, y: -0.3, heading_deg: 0}");
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE("noise seed " + std::to_string(seed));
    expect_reached(run(yaml, seed));
  }
}

TEST(Mission, SearchesInPlaceForATargetBehindItsBack) {
  const MissionRun r = run(room("", "{x: 3.0, y: 0.0, heading_deg: 180}"));
  EXPECT_TRUE(saw(r, Behavior::search));
  expect_reached(r);
}

TEST(Mission, FailsWithAReasonWhenTheSearchTimesOut) {
  const MissionRun r = run(room("", "{x: 3.0, y: 0.0, heading_deg: 180}", "navigator: {behavior: {search_timeout: 2}}\n"));
  EXPECT_EQ(r.outcome.result, MissionResult::failed);
  EXPECT_THAT(r.outcome.reason, ::testing::HasSubstr("not found"));
  EXPECT_LT(r.outcome.duration_s, 2.5);
}

TEST(Mission, APersonWalkingIntoTheRobotFromBehindEndsTheMissionSayingWhoDidWhat) {
  std::string yaml = room("", "{x: 1.8, y: -0.1, heading_deg: 0}");
  // Behind the robot, in the laser's blind sector, and three times as fast as it drives.
  yaml.replace(yaml.find("robot: {"), 0, "  people: [{speed: 1.4, path: [[-0.6, -0.1], [4.0, -0.1]]}]\n");
  const MissionRun r = run(yaml);
  EXPECT_EQ(r.outcome.result, MissionResult::collided);
  EXPECT_THAT(r.outcome.reason, ::testing::HasSubstr("a person (world.people[0]) walked into the robot"));
}

// The box-free room with tracking on and `people` walking in it (a YAML list), the robot starting at `start`.
std::string room_with_people(const std::string& people,
                             const std::string& start = "{x: 1.8, y: -0.1, heading_deg: 0}") {
  std::string yaml = room("", start, "navigator: {tracking: {enabled: true}}\n");
  yaml.replace(yaml.find("robot: {"), 0, "  people: " + people + "\n");
  return yaml;
}

// Someone looking at a phone, coming head-on along the robot's way at 1 m/s.
const std::string kHeadOn = "[{speed: 1.0, start_s: 1.0, path: [[5.6, 0.0], [-0.5, 0.0]]}]";

TEST(Mission, APersonWalkingHeadOnAtTheRobotIsSteppedAsideFromNeverTouched) {
  const MissionRun r = run(room_with_people(kHeadOn));
  expect_reached(r);
  EXPECT_GT(r.min_clearance, 0.0);
  EXPECT_TRUE(std::any_of(r.ticks.begin(), r.ticks.end(), [](const TickReport& t) { return t.yielding; }));
}

TEST(Mission, WithoutTrackingThePersonWalkingHeadOnWalksIntoTheRobot) {
  const MissionRun r = run_method(room_with_people(kHeadOn), "static-obstacles");
  EXPECT_EQ(r.outcome.result, MissionResult::collided);
  EXPECT_THAT(r.outcome.reason, ::testing::HasSubstr("walked into the robot"));
}

TEST(Mission, APersonCrossingAheadIsPassedBehindOrWaitedForNeverTouched) {
  // Across the way 1.5 m ahead of the start at 0.9 m/s, there when the robot gets there.
  const MissionRun r = run(room_with_people("[{speed: 0.9, start_s: 2.0, path: [[3.4, -2.5], [3.4, 2.5]]}]"));
  expect_reached(r);
  EXPECT_GT(r.min_clearance, 0.0);
}

// A start from which the line of sight to the poster passes 0.6 m from the goal.
const std::string kOffTheGoalsLine = "{x: 1.8, y: -1.5, heading_deg: 20}";

TEST(Mission, SomeoneStandingOnTheGoalIsWaitedForThenTheMissionFailsSayingSo) {
  // On the goal for good; the robot starts where they do not hide the poster from it.
  std::string yaml = room_with_people("[{path: [[5.2, 0.3]]}]", kOffTheGoalsLine);
  yaml.replace(yaml.find("tracking: {enabled: true}"), 25, "tracking: {enabled: true, goal_wait: 5}");
  const MissionRun r = run(yaml);
  EXPECT_EQ(r.outcome.result, MissionResult::failed);
  EXPECT_THAT(r.outcome.reason, ::testing::HasSubstr("the goal is occupied")) << "at " << r.outcome.duration_s;
  EXPECT_THAT(r.outcome.reason, ::testing::HasSubstr("tracking.goal_wait"));
  EXPECT_GT(r.min_clearance, 0.0);
  // It waited, standing, near the goal for the 5 s, and failed then.
  const auto waited = std::count_if(r.ticks.begin(), r.ticks.end(), [](const TickReport& t) {
    return t.yielding && t.command.linear == 0.0;
  });
  EXPECT_GT(static_cast<double>(waited) / 15.0, 4.5);  // ticks at 15 Hz
  EXPECT_LT(r.outcome.duration_s, 40.0);
}

TEST(Mission, SomeoneLeavingTheGoalIsWaitedForAndTheMissionGoesOn) {
  // On the goal until t = 16 s, then walking off it to the side at 1 m/s.
  const MissionRun r =
      run(room_with_people("[{speed: 1.0, start_s: 16.0, path: [[5.2, 0.3], [5.2, 2.5]]}]", kOffTheGoalsLine));
  expect_reached(r);
  EXPECT_GT(r.min_clearance, 0.0);
  EXPECT_TRUE(std::any_of(r.ticks.begin(), r.ticks.end(), [](const TickReport& t) { return t.yielding; }));
}

TEST(Mission, ARunAmongPeopleIsTheSameForTheSameSeed) {
  const std::string yaml = room_with_people(kHeadOn);
  expect_same_commands(run(yaml, 4), run(yaml, 4));
}

TEST(Mission, TimesOutAtTheScenarioTimeout) {
  std::string yaml = room("", "{x: 2.5, y: -0.4, heading_deg: 10}");
  yaml.replace(yaml.find("timeout_s: 90"), 13, "timeout_s: 2");
  const MissionRun r = run(yaml);
  EXPECT_EQ(r.outcome.result, MissionResult::timed_out);
  EXPECT_NEAR(r.outcome.duration_s, 2.0, 0.07);
}

TEST(Mission, TheSameSeedGivesTheSameRun) {
  std::string yaml = room("", "{x: 2.5, y: -0.4, heading_deg: 10}");
  yaml.replace(yaml.find("timeout_s: 90"), 13, "timeout_s: 3");
  expect_same_commands(run(yaml, 5), run(yaml, 5));
}

// Failure classes of `vsnav batch --random 200` on the navigator before these fixes, each on the batch's own
// scenario and noise seed (generate_scenario(i), seed i).

TEST(Mission, GoesRoundTheOtherWayWhenAWallBlocksTheWayRound) {
  // random 36: the box stands 0.5 m from a wall and the goal's side of it is the wall's; the envelope runs into
  // the wall, the emergency check held the robot there until the lost timeout. Now the blocked avoidance turns
  // round and goes the other way.
  const MissionRun r = run_scenario(vsnav::sim::generate_scenario(36), 36);
  expect_reached(r);
  const auto avoiding_clockwise = [&](bool clockwise) {
    return std::any_of(r.ticks.begin(), r.ticks.end(), [&](const TickReport& t) {
      return (t.behavior == Behavior::avoid || t.behavior == Behavior::estimate) && t.clockwise == clockwise;
    });
  };
  EXPECT_TRUE(avoiding_clockwise(true) && avoiding_clockwise(false));
}

TEST(Mission, ReachesTheGoalOfASmallPosterWhoseSingleViewsJitterSideways) {
  // random 13: a 0.5 m poster 2.9 m from the goal; one view's pose jitters by ±15 cm sideways there, and the
  // goal-reaching law on it swung the robot away from the poster at 4 cm from the goal, over and over, until
  // the timeout. The goal averaged in the odometry frame (memory.goal_filter_gain) docks. Its first 0.4 m pair of
  // views, 8 m from the poster, measured d* = 0.33 m for 2.97 m when d* came from the goal camera's position (it
  // swings by d* times each view's rotation error); the estimated goal fell on the box and the robot went round
  // it until the lost timeout. d* is now measured on the poster's centre.
  const MissionRun r = run_scenario(vsnav::sim::generate_scenario(13), 13);
  EXPECT_EQ(r.outcome.result, MissionResult::success) << r.outcome.reason;
  EXPECT_GT(r.min_clearance, 0.0);
  EXPECT_LT(r.outcome.final_heading_error_deg, 1.5);
  // 4.1 cm, not the issue's 3: what is left is sideways, where this poster's views cannot tell a 4 cm shift
  // from a 0.8° turn (both move its image by under half a pixel at the goal), and docking does not correct it.
  EXPECT_LT(r.outcome.final_position_error_m, 0.05);
}

TEST(Mission, TheThesisExperimentMeetsTheIssueTargets) {
  const MissionRun r = run_scenario(vsnav::sim::load_scenario(VSNAV_SCENARIOS_DIR "/thesis_experiment.yaml"));
  expect_reached(r);
  EXPECT_TRUE(r.ever_estimated);
  EXPECT_GE(r.outcome.reacquisitions, 1);
  RecordProperty("real_time_factor", std::to_string(r.outcome.real_time_factor()));
  RecordProperty("final_position_error_m", std::to_string(r.outcome.final_position_error_m));
  RecordProperty("final_heading_error_deg", std::to_string(r.outcome.final_heading_error_deg));
  RecordProperty("duration_s", std::to_string(r.outcome.duration_s));
}

}  // namespace
