// Closed-loop missions of the final approach (control/final_approach.hpp): rendered images through the tracker,
// simulated scans through the obstacle pipeline and the safety guard, the robot docking where a user would put it.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "vsnav/experiments/mission.hpp"
#include "vsnav/sim/scenario.hpp"

namespace {

using vsnav::experiments::MissionOutcome;
using vsnav::experiments::MissionResult;

struct DockingRun {
  MissionOutcome outcome;
  double least_clearance = 1e9;  // [m] the robot's body to the nearest surface
  int back_offs = 0;             // times the robot began to back off (υ < 0 after υ ≥ 0)
};

DockingRun dock(const std::string& yaml, std::uint64_t seed = 1) {
  const vsnav::sim::Scenario scenario = vsnav::sim::parse_scenario(yaml, ".");
  DockingRun run;
  double last_linear = 0.0;
  run.outcome = vsnav::experiments::run_mission(
      scenario, seed, vsnav::experiments::navigator_config_for(scenario),
      [&](const vsnav::navigation::TickReport& report, const vsnav::sim::GroundTruth& truth,
          const vsnav::navigation::SensorFrame&) {
        run.least_clearance = std::min(run.least_clearance, truth.clearance);
        run.back_offs += report.command.linear < 0.0 && last_linear >= 0.0 ? 1 : 0;
        last_linear = report.command.linear;
      });
  return run;
}

// A 6 m × 4 m room; the poster on the far wall with its edge 0.4 m from the side wall at y = 2, the goal 2 m in
// front of it, 0.4 m from that wall (its body's edge 0.15 m from it).
std::string beside_a_wall(const std::string& start, const std::string& navigator = "") {
  return R"(
name: docking_test
world:
  walls: [[[-1, -2], [5, -2], [5, 2], [-1, 2], [-1, -2]]]
  posters: [{id: goal, image: procedural:24, size: [0.5, 0.66], center: [5.0, 1.35, 1.2], facing_deg: 180}]
robot: {start: )" + start + R"(}
mission: {landmark: goal, goal: {x: 3.0, y: 1.6, heading_deg: 0}, timeout_s: 120}
)" + navigator;
}

TEST(Docking, AGoalFortyCentimetresFromASideWallIsDockedAtWithinACentimetreKeepingTheMargin) {
  // From the middle of the room, the goal ahead and well to the left: the approach comes in across the axis.
  const DockingRun r = dock(beside_a_wall("{x: 0.5, y: 0.2, heading_deg: 20}"));
  ASSERT_EQ(r.outcome.result, MissionResult::success) << r.outcome.reason;
  EXPECT_LT(r.outcome.final_position_error_m, 0.01);
  EXPECT_LT(r.outcome.final_heading_error_deg, 0.5);
  EXPECT_GE(r.least_clearance, 0.1);  // safety.margin.min_clearance (#13), with the wall 0.15 m from the goal's body
}

TEST(Docking, AGoalBesideACorridorsWallIsDockedAtThoughEveryPathToItsStagingPoseGrazesTheWall) {
  // corridor_16 of `vsnav batch --layout corridor`: the goal 0.4 m from the wall, its staging pose 0.36 m, past
  // boxes along that wall. Predicted with safety.prediction_margin the path to the staging pose touched the wall,
  // the avoidance took the robot away along it, and the robot came back round and round until the time-out.
  const DockingRun r = dock(R"(
name: corridor_16
world:
  walls: [[[0, -1.1635], [10.591, -1.1635], [10.591, 1.1635], [0, 1.1635], [0, -1.1635]]]
  posters:
    - {id: goal, image: procedural:16, size: [0.6367, 0.8386], center: [10.591, -0.5842, 1.1608], facing_deg: 180}
  obstacles:
    - cylinder: {center: [5.4547, 0.3716], radius: 0.1034, height: 1}
    - box: {center: [5.1966, -0.8937], size: [0.6263, 0.4997], yaw_deg: 0, height: 1.0}
    - box: {center: [5.1656, -0.9477], size: [1.0472, 0.3916], yaw_deg: 0, height: 0.62}
    - box: {center: [5.9707, -0.938], size: [1.2303, 0.411], yaw_deg: 0, height: 0.73}
robot: {start: {x: 1.008, y: -0.144, heading_deg: -1.74}}
mission: {landmark: goal, goal: {x: 7.7192, y: -0.7588, heading_deg: 4.625}, timeout_s: 180}
)",
                            2);
  ASSERT_EQ(r.outcome.result, MissionResult::success) << r.outcome.reason;
  EXPECT_LT(r.outcome.duration_s, 90.0);  // 44 s
  EXPECT_LT(r.outcome.final_position_error_m, 0.01);
  EXPECT_GE(r.least_clearance, 0.1);
}

TEST(Docking, ATightToleranceTheEstimateCannotMeetFailsSayingSoInsteadOfTimingOut) {
  // 0.1 mm: under the visual estimate's noise, so every arrival is outside it and the approach backs off again.
  const DockingRun r = dock(beside_a_wall("{x: 0.5, y: 1.4, heading_deg: 0}",
                                          "navigator: {servo: {goal: {position_tolerance: 0.0001}, "
                                          "final_approach: {max_back_offs: 2}}}\n"));
  EXPECT_EQ(r.outcome.result, MissionResult::failed) << r.outcome.reason;
  EXPECT_THAT(r.outcome.reason, ::testing::HasSubstr("the final approach could not bring the robot within"));
  EXPECT_THAT(r.outcome.reason, ::testing::HasSubstr("(servo.goal.position_tolerance)"));
  EXPECT_THAT(r.outcome.reason, ::testing::HasSubstr("after 2 back-offs (servo.final_approach.max_back_offs)"));
  EXPECT_GE(r.back_offs, 2);
  EXPECT_LT(r.outcome.duration_s, 100.0);  // as soon as it knew, before mission.timeout_s (120 s)
}

}  // namespace
