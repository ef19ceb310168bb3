// The closed-loop case of issue #8 item 3 (scenarios/target_behind_camera.yaml): the four-step switching scheme
// from 1.5 m off the goal axis drives the robot past the poster's lines of sight, so the virtual target passes
// through the image plane and behind it. On perspective features the law has no command there; on spherical
// ones it reaches the goal within THESIS §8's targets (2 cm, 1°).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "vsnav/experiments/mission.hpp"
#include "vsnav/navigation/navigator_config.hpp"
#include "vsnav/sim/scenario.hpp"

namespace {

using vsnav::experiments::MissionOutcome;
using vsnav::experiments::MissionResult;
using vsnav::navigation::Behavior;
using vsnav::navigation::FeatureModel;
using vsnav::navigation::TargetState;
using vsnav::navigation::TickReport;

struct MissionRun {
  MissionOutcome outcome;
  int ticks_behind = 0;     // ticks with a virtual corner at or behind the image plane (see kImagePlane)
  int ticks_no_pixels = 0;  // ... of which the report has no virtual corners in pixels
  int goal_commands_behind = 0;  // ... of which the goal task commanded a motion
};

// A bearing this close to the image plane (1 mrad) or behind it: the perspective navigator gives up on a point
// law when a corner's depth is below 1 mm, a few tenths of a mrad at the poster's distance here.
constexpr double kImagePlane = 1e-3;

MissionRun run(FeatureModel features) {
  const vsnav::sim::Scenario scenario =
      vsnav::sim::load_scenario(std::filesystem::path(VSNAV_SCENARIOS_DIR) / "target_behind_camera.yaml");
  vsnav::navigation::NavigatorConfig config = vsnav::experiments::navigator_config_for(scenario);
  config.servo.features = features;
  MissionRun result;
  result.outcome = vsnav::experiments::run_mission(
      scenario, 0, config, [&](const TickReport& tick, const vsnav::sim::GroundTruth&) {
        if (tick.target != TargetState::estimated || !tick.target_bearings) {
          return;
        }
        const auto& bearings = *tick.target_bearings;
        if (std::any_of(bearings.begin(), bearings.end(), [](const Eigen::Vector3d& b) { return b.z() < kImagePlane; })) {
          ++result.ticks_behind;
          result.ticks_no_pixels += tick.virtual_corners ? 0 : 1;
          const bool moving = tick.goal_command.linear != 0.0 || tick.goal_command.angular != 0.0;
          result.goal_commands_behind += moving ? 1 : 0;
        }
      });
  return result;
}

TEST(SphericalNavigation, PerspectiveFeaturesLeaveTheRobotStuckOnceTheVirtualTargetIsBehindTheCamera) {
  const MissionRun perspective = run(FeatureModel::perspective);
  // What happens: in step 2 the first corner crosses the image plane, the law has no features and no command,
  // the robot stands still facing the side wall until the target has been lost for behavior.lost_timeout.
  EXPECT_EQ(perspective.outcome.result, MissionResult::failed);
  EXPECT_THAT(perspective.outcome.reason, ::testing::HasSubstr("lost"));
  EXPECT_GT(perspective.ticks_behind, 100);
  // No virtual corners in pixels and no command there, but for the few ticks while the corner comes within
  // 1 mrad of the image plane at a depth still above the navigator's 1 mm.
  EXPECT_GE(perspective.ticks_no_pixels, perspective.ticks_behind - 5);
  EXPECT_LE(perspective.goal_commands_behind, 5);
  EXPECT_GT(perspective.outcome.final_position_error_m, 2.0);  // [m] it never got past the start's x
  EXPECT_GT(perspective.outcome.final_heading_error_deg, 80.0);  // [deg] still facing the axis (step 1's 90°)
}

TEST(SphericalNavigation, SphericalFeaturesServoThroughAndReachTheGoalWithinTheThesisTargets) {
  const MissionRun spherical = run(FeatureModel::spherical);
  EXPECT_EQ(spherical.outcome.result, MissionResult::success) << spherical.outcome.reason;
  EXPECT_GT(spherical.ticks_behind, 100);  // the same situation ...
  EXPECT_GT(spherical.goal_commands_behind, spherical.ticks_behind / 2);  // ... and the law drives on through it
  EXPECT_LT(spherical.outcome.final_position_error_m, 0.02);  // [m] THESIS §8's target for the switching scheme
  EXPECT_LT(spherical.outcome.final_heading_error_deg, 1.0);  // [deg]
}

}  // namespace
