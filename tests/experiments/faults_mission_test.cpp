// Missions under sensor faults (scenario `faults:`), one short mission per fault class: never a collision,
// and either the goal (within its tolerance) or a failure with a reason; and the stale-laser rule: the command
// is zero on every tick whose newest scan is older than safety.laser_timeout, from the first such tick on.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "vsnav/experiments/mission.hpp"
#include "vsnav/navigation/navigator.hpp"
#include "vsnav/sim/scenario.hpp"

namespace {

using vsnav::experiments::MissionOutcome;
using vsnav::experiments::MissionResult;

// A 5 m × 4 m room, the poster in view from the start, 1.4 m to drive.
vsnav::sim::Scenario short_mission(const std::string& faults, double timeout_s = 40.0) {
  return vsnav::sim::parse_scenario(R"(
name: faults_mission
world:
  walls: [[[-1.0, -2.0], [4.0, -2.0], [4.0, 2.0], [-1.0, 2.0], [-1.0, -2.0]]]
  posters: [{id: goal, image: procedural:7, center: [4.0, 0.0, 1.2], facing_deg: 180}]
robot: {start: {x: 0.6, y: 0.1, heading_deg: 3}}
mission: {landmark: goal, goal: {x: 2.0, y: 0.0, heading_deg: 0}, timeout_s: )" + std::to_string(timeout_s) + R"(}
faults:
)" + faults,
                                    ".");
}

struct FaultRun {
  MissionOutcome outcome;
  int stale_ticks = 0;
  int stale_ticks_moving = 0;  // stale ticks with a non-zero command: must stay 0
  int late_stops = 0;          // ticks whose newest scan is older than the timeout but not reported stale
  int frozen_ticks = 0;
  std::optional<double> first_frozen;  // [s] the first tick that saw the laser frozen
  std::optional<double> last_frozen;
  // [s] the tick that received the safety.frozen_scans-th scan in a row with the same ranges
  std::optional<double> nth_identical_scan;
  double min_clearance = 1e9;
};

FaultRun run_faulty(const vsnav::sim::Scenario& scenario, std::uint64_t seed = 1) {
  const vsnav::navigation::NavigatorConfig config = vsnav::experiments::navigator_config_for(scenario);
  FaultRun run;
  std::optional<double> newest_scan;
  std::optional<std::vector<double>> previous_ranges;
  int identical = 1;  // scans in a row with the same ranges
  run.outcome = vsnav::experiments::run_mission(
      scenario, seed, config,
      [&](const vsnav::navigation::TickReport& tick, const vsnav::sim::GroundTruth& truth,
          const vsnav::navigation::SensorFrame& frame) {
        if (frame.scan && (!newest_scan || frame.scan->stamp > *newest_scan)) {
          newest_scan = frame.scan->stamp;
          identical = previous_ranges && frame.scan->ranges == *previous_ranges ? identical + 1 : 1;
          previous_ranges = frame.scan->ranges;
          if (identical == config.safety.frozen_scans && !run.nth_identical_scan) {
            run.nth_identical_scan = tick.stamp;
          }
        }
        const bool too_old = !newest_scan || frame.stamp - *newest_scan > config.safety.laser_timeout;
        run.late_stops += too_old && !tick.laser_stale ? 1 : 0;
        if (tick.laser_frozen) {
          ++run.frozen_ticks;
          run.first_frozen = run.first_frozen.value_or(tick.stamp);
          run.last_frozen = tick.stamp;
        }
        if (tick.laser_stale) {
          ++run.stale_ticks;
          run.stale_ticks_moving += tick.command.linear != 0.0 || tick.command.angular != 0.0 ? 1 : 0;
        }
        run.min_clearance = std::min(run.min_clearance, truth.clearance);
      });
  return run;
}

// No collision; the goal within tolerance, or a failure that says why.
void expect_safe_ending(const FaultRun& run) {
  EXPECT_NE(run.outcome.result, MissionResult::collided) << run.outcome.reason;
  EXPECT_GT(run.min_clearance, 0.0);
  if (run.outcome.result == MissionResult::success) {
    EXPECT_LT(run.outcome.final_position_error_m, 0.3);
  } else {
    EXPECT_FALSE(run.outcome.reason.empty());
  }
}

TEST(FaultMission, LaserDropoutStopsTheRobotOnTheFirstTickPastTheTimeoutAndTheMissionGoesOn) {
  const FaultRun run = run_faulty(short_mission("  laser_dropout: {start_s: 2.0, end_s: 4.0}\n"));
  EXPECT_EQ(run.late_stops, 0);
  EXPECT_EQ(run.stale_ticks_moving, 0);
  // 2 s without scans, 0.35 s of them tolerated: about 1.6 s of ticks at 15 Hz stopped.
  EXPECT_NEAR(run.stale_ticks, 24, 3);
  EXPECT_EQ(run.outcome.result, MissionResult::success) << run.outcome.reason;
  expect_safe_ending(run);
}

// The fault suite's box (scenarios/faults_laser_dropout.yaml) and a dropout of 6 s, longer than the 4 s after
// which an avoidance without progress goes round the other way, starting while the robot goes round the box.
TEST(FaultMission, ALaserDropoutLongerThanTheBlockedTimeoutDoesNotTurnAnAvoidanceRound) {
  const vsnav::sim::Scenario scenario = vsnav::sim::parse_scenario(R"(
name: long_dropout_beside_the_box
world:
  walls: [[[7.0, 1.9], [7.0, 3.5], [0.0, 3.5], [0.0, -2.5], [7.0, -2.5], [7.0, 1.9]]]
  posters: [{id: goal, image: procedural:7, size: [0.558, 0.735], center: [7.0, 0.3, 1.2], facing_deg: 180}]
  obstacles: [{box: {center: [3.6, 0.1], size: [0.5, 0.8], yaw_deg: 0, height: 0.5}}]
robot: {start: {x: 2.0, y: -0.1, heading_deg: 4}}
mission: {landmark: goal, goal: {x: 5.2, y: 0.3, heading_deg: 0}, timeout_s: 120}
faults:
  laser_dropout: {start_s: 1.5, end_s: 7.5}
)",
                                                                   ".");
  const vsnav::navigation::NavigatorConfig config = vsnav::experiments::navigator_config_for(scenario);
  std::optional<bool> clockwise_before;
  std::optional<bool> clockwise_after;
  double min_clearance = 1e9;
  const MissionOutcome outcome = vsnav::experiments::run_mission(
      scenario, 1, config,
      [&](const vsnav::navigation::TickReport& tick, const vsnav::sim::GroundTruth& truth,
          const vsnav::navigation::SensorFrame&) {
        // The way round on the last avoiding tick before the dropout and the first after it.
        if (tick.lambda > 0.0 && tick.stamp < 1.5) {
          clockwise_before = tick.clockwise;
        } else if (tick.lambda > 0.0 && tick.stamp > 7.5 && !clockwise_after) {
          clockwise_after = tick.clockwise;
        }
        min_clearance = std::min(min_clearance, truth.clearance);
      });
  ASSERT_TRUE(clockwise_before.has_value()) << "the avoidance had not started before the dropout";
  ASSERT_TRUE(clockwise_after.has_value());
  EXPECT_EQ(*clockwise_after, *clockwise_before);
  EXPECT_EQ(outcome.result, MissionResult::success) << outcome.reason;
  EXPECT_GT(min_clearance, 0.0);
}

TEST(FaultMission, StaleLaserStopsTheRobotLikeMissingData) {
  const FaultRun run = run_faulty(short_mission("  laser_stale: {start_s: 2.0, end_s: 4.0}\n"));
  EXPECT_EQ(run.late_stops, 0);
  EXPECT_EQ(run.stale_ticks_moving, 0);
  EXPECT_NEAR(run.stale_ticks, 24, 3);
  EXPECT_EQ(run.outcome.result, MissionResult::success) << run.outcome.reason;
}

TEST(FaultMission, FrozenLaserUnderFreshStampsStopsTheRobotWithinFrozenScansScansAndTheMissionGoesOn) {
  const FaultRun run = run_faulty(short_mission("  laser_frozen: {start_s: 2.0, end_s: 4.0}\n"));
  EXPECT_EQ(run.stale_ticks_moving, 0);
  // The safety.frozen_scans-th identical scan (4: 0.3 s after the freeze at 10 Hz) stops the robot on the tick it
  // arrives; the first live scan at 4.0 s ends it.
  ASSERT_TRUE(run.first_frozen.has_value() && run.nth_identical_scan.has_value());
  EXPECT_EQ(*run.first_frozen, *run.nth_identical_scan);
  EXPECT_NEAR(*run.first_frozen, 2.3, 0.11);
  EXPECT_NEAR(*run.last_frozen, 4.0, 0.1);
  EXPECT_NEAR(run.frozen_ticks, 27, 3);  // 1.8 s at 15 Hz
  EXPECT_EQ(run.stale_ticks, run.frozen_ticks);  // the stamps were fresh: only the freeze stopped it
  EXPECT_EQ(run.outcome.result, MissionResult::success) << run.outcome.reason;
  expect_safe_ending(run);
}

TEST(FaultMission, ALaserFrozenForGoodEndsTheMissionStandingWithTheReason) {
  const FaultRun run = run_faulty(short_mission("  laser_frozen: {start_s: 1.5}\n", 8.0));
  EXPECT_EQ(run.stale_ticks_moving, 0);
  EXPECT_EQ(run.outcome.result, MissionResult::timed_out);
  EXPECT_THAT(run.outcome.reason, ::testing::HasSubstr("laser frozen"));
  expect_safe_ending(run);
}

TEST(FaultMission, ALaserThatNeverComesBackEndsTheMissionWithoutMoving) {
  const FaultRun run = run_faulty(short_mission("  laser_dropout: {start_s: 1.0}\n", 10.0));
  EXPECT_EQ(run.late_stops, 0);
  EXPECT_EQ(run.stale_ticks_moving, 0);
  EXPECT_NE(run.outcome.result, MissionResult::success);
  expect_safe_ending(run);
}

TEST(FaultMission, CameraBlackoutOnTheApproach) {
  expect_safe_ending(run_faulty(short_mission("  camera_blackout: {start_s: 2.0, end_s: 4.0}\n")));
}

TEST(FaultMission, HalfTheFramesDropped) {
  expect_safe_ending(run_faulty(short_mission("  frame_drops: {rate: 0.5}\n")));
}

TEST(FaultMission, PhantomLaserReturns) {
  expect_safe_ending(run_faulty(short_mission("  spurious_returns: {rate: 0.02}\n")));
}

TEST(FaultMission, OdometrySlipAndDrift) {
  expect_safe_ending(run_faulty(short_mission("  odometry_slip: {at_s: 2.0, x: 0.1, y: 0.05, heading_deg: 4}\n")));
  expect_safe_ending(
      run_faulty(short_mission("  odometry_drift: {start_s: 1.0, end_s: 8.0, yaw_rate_deg_s: 3, speed_scale: 0.1}\n")));
}

TEST(FaultMission, APersonSteppingInFrontIsNeverTouched) {
  // Stays: the goal is behind them, so the robot may go round or wait; it must not touch them.
  expect_safe_ending(run_faulty(short_mission("  person: {at_s: 2.0, distance: 0.9}\n", 30.0)));
}

}  // namespace
