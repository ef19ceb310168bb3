// Issue #21's closed-loop cases: the narrow corridor (a 2 m corridor with a post, the robot starting 0.25 m from a
// wall) and the doorway (a door 1.0 m wide in a thick wall, a bin behind it), each with three noise seeds. The
// robot reaches the goal, never comes nearer than the margin (safety.min_clearance, 0.10 m) to anything, and never
// drives with its leading edge where the laser has not looked. Through a door 0.6 m wide it does not go: the mission
// fails with that reason; a gap as narrow behind a door it has passed does not stop it. Turned round in a gap, the
// robot does not head back into it.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include "vsnav/experiments/mission.hpp"
#include "vsnav/sim/scenario.hpp"

namespace {

using vsnav::experiments::MissionResult;

struct IndoorRun {
  vsnav::experiments::MissionOutcome outcome;
  double least_clearance = 1e9;  // [m] true, from the body to the nearest surface
  double blind_motion = 0.0;     // [m] true distance driven on ticks whose leading edge is unseen
  bool collided = false;
};

vsnav::sim::Scenario load(const std::string& file) {
  return vsnav::sim::load_scenario(std::filesystem::path(VSNAV_SCENARIOS_DIR) / file);
}

IndoorRun run_indoor(const vsnav::sim::Scenario& scenario, std::uint64_t seed) {
  IndoorRun run;
  Eigen::Vector2d last_position = scenario.robot.start.translation();
  run.outcome = vsnav::experiments::run_mission(
      scenario, seed, vsnav::experiments::navigator_config_for(scenario),
      [&](const vsnav::navigation::TickReport& report, const vsnav::sim::GroundTruth& truth,
          const vsnav::navigation::SensorFrame&) {
        const Eigen::Vector2d position = truth.world_T_robot.translation();
        if (report.leading_edge_unseen) {
          run.blind_motion += (position - last_position).norm();
        }
        last_position = position;
        run.least_clearance = std::min(run.least_clearance, truth.clearance);
        run.collided = run.collided || truth.collided;
      });
  return run;
}

// The run reached the goal, never touched anything nor came within the margin, and never drove blind.
void expect_safe_success(const IndoorRun& run) {
  EXPECT_EQ(run.outcome.result, MissionResult::success) << run.outcome.reason;
  EXPECT_FALSE(run.collided);
  EXPECT_GE(run.least_clearance, 0.10);  // safety.min_clearance
  EXPECT_EQ(run.blind_motion, 0.0);
}

// A scenario of tests/data.
vsnav::sim::Scenario load_test_data(const std::string& file) {
  return vsnav::sim::load_scenario(std::filesystem::path(VSNAV_TEST_DATA_DIR) / file);
}

class IndoorMission : public testing::TestWithParam<std::tuple<std::string, std::uint64_t>> {};

TEST_P(IndoorMission, ReachesTheGoalKeepingTheMarginAndNeverDrivingBlind) {
  const auto& [file, seed] = GetParam();
  const IndoorRun run = run_indoor(load(file), seed);
  expect_safe_success(run);
  EXPECT_LT(run.outcome.final_position_error_m, 0.05);
}

INSTANTIATE_TEST_SUITE_P(NarrowCorridorAndDoorway, IndoorMission,
                         testing::Combine(testing::Values("narrow_corridor.yaml", "doorway.yaml"),
                                          testing::Values(1u, 2u, 3u)),
                         [](const testing::TestParamInfo<IndoorMission::ParamType>& run) {
                           const std::string file = std::get<0>(run.param);
                           return file.substr(0, file.find('.')) + "_seed" + std::to_string(std::get<1>(run.param));
                         });

// scenarios/doorway.yaml with its door narrowed from 1.0 m to 0.6 m: its jambs at y = ±0.3 (walls 1 and 2 are the
// dividing wall's two halves, 0.1 m thick at x = 3.95 … 4.05).
vsnav::sim::Scenario narrow_door() {
  vsnav::sim::Scenario scenario = load("doorway.yaml");
  std::vector<std::vector<Eigen::Vector2d>>& walls = scenario.world.walls;
  walls.at(1) = {{3.95, -2.5}, {4.05, -2.5}, {4.05, -0.3}, {3.95, -0.3}, {3.95, -2.5}};
  walls.at(2) = {{3.95, 0.3}, {4.05, 0.3}, {4.05, 2.5}, {3.95, 2.5}, {3.95, 0.3}};
  return scenario;
}

class NarrowDoor : public testing::TestWithParam<std::uint64_t> {};

TEST_P(NarrowDoor, ADoorNarrowerThanTheRobotAndItsMarginIsRefusedWithItsReason) {
  const IndoorRun run = run_indoor(narrow_door(), GetParam());
  EXPECT_EQ(run.outcome.result, MissionResult::failed);
  EXPECT_THAT(run.outcome.reason, testing::HasSubstr("no way through"));
  EXPECT_THAT(run.outcome.reason, testing::HasSubstr("under 2·(robot.radius + safety.min_clearance) = 0.700 m"));
  EXPECT_FALSE(run.collided);
  EXPECT_GE(run.least_clearance, 0.10);
  EXPECT_EQ(run.blind_motion, 0.0);
  EXPECT_LT(run.outcome.duration_s, 60.0);  // the reason comes before the lost timeout's
}

INSTANTIATE_TEST_SUITE_P(ThreeSeeds, NarrowDoor, testing::Values(1u, 2u, 3u));

TEST(IndoorMission, AGapBetweenADoorsJambAndABoxBelowItIsNotRefusedFromPastTheDoor) {
  // tests/data/doorway_7.yaml: a box against the wall just past the door, 0.54 m below its jamb. Going round the jamb
  // 0.8 m from that gap, each way round in turn pointed at it; it is refused only once the robot is about to enter it.
  const IndoorRun run = run_indoor(load_test_data("doorway_7.yaml"), 7);
  expect_safe_success(run);
  EXPECT_LT(run.outcome.final_position_error_m, 0.01);
}

TEST(IndoorMission, TurnedRoundInAGapTheRobotDoesNotHeadBackIntoIt) {
  // tests/data/corridor_39.yaml: sliding along the margin, the robot goes into the gap of 0.73 m between the
  // cylinder and the wall, is blocked at the box beyond and turns round. Facing back, it loses the cylinder from
  // the laser's view; the new avoidance of the wall does not go the goal's way, back into the gap (it did, over and
  // over, until the mission's time-out), but round the cylinder's other side.
  const IndoorRun run = run_indoor(load_test_data("corridor_39.yaml"), 39);
  expect_safe_success(run);
  EXPECT_LT(run.outcome.duration_s, 90.0);
}

}  // namespace
