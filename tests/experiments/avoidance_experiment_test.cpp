// Scenario tests: the avoidance reproductions against the targets.
#include "vsnav/experiments/avoidance_experiment.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "vsnav/error.hpp"

namespace vsnav::experiments {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using control::SwitchingMode;

struct Case {
  AvoidanceMethod method;
  const char* name;
};

class AvoidanceScenarioTest : public ::testing::TestWithParam<Case> {};

TEST_P(AvoidanceScenarioTest, SmoothSwitchingMeetsEveryTarget) {
  const AvoidanceScenario scenario = thesis_avoidance_scenario(GetParam().method, SwitchingMode::smooth);
  const AvoidanceSummary summary = simulate_avoidance(scenario).summary;
  EXPECT_FALSE(summary.collided);
  EXPECT_GE(summary.min_clearance_m, scenario.envelopes.d0 - 0.02);
  EXPECT_TRUE(summary.went_round);
  EXPECT_LT(summary.final_lateral_error_m, 0.02);
  EXPECT_LE(summary.max_lambda_step, 0.05);
  EXPECT_TRUE(check_targets(scenario, summary).all_required());
}

TEST_P(AvoidanceScenarioTest, DirectSwitchingMeetsTheClearanceTargetWhenTimedByPrediction) {
  // The switch (λ 0 → 1 in one step) comes when the motion prediction finds the robot inside ξ₀ if it
  // waited one more step (docs/control.md), so the turn the limits allow ends on ξ₀.
  const AvoidanceScenario scenario = thesis_avoidance_scenario(GetParam().method, SwitchingMode::direct);
  const AvoidanceRun run = simulate_avoidance(scenario);
  const AvoidanceSummary& summary = run.summary;
  EXPECT_FALSE(summary.collided);
  EXPECT_GE(summary.min_clearance_m, scenario.envelopes.d0 - 0.02);
  EXPECT_TRUE(summary.went_round);
  EXPECT_LT(summary.final_lateral_error_m, 0.02);
  EXPECT_EQ(summary.max_lambda_step, 1.0);  // the switch itself
  for (const AvoidanceSample& sample : run.samples) {
    EXPECT_TRUE(sample.lambda == 0.0 || sample.lambda == 1.0) << "t = " << sample.t;
  }
  EXPECT_TRUE(check_targets(scenario, summary).all_required());
}

TEST_P(AvoidanceScenarioTest, DirectSwitchingAtD0AloneDipsInsideTheEnvelope) {
  // Without the prediction (eq. 2.13 alone) the robot, heading straight at the obstacle, turns only on ξ₀
  // and needs 0.1–0.2 m for the turn under |ω| ≤ 2 rad/s, |ω̇| ≤ 4 rad/s²: it misses the clearance target
  // (but never touches). This is what the prediction fixes.
  AvoidanceScenario scenario = thesis_avoidance_scenario(GetParam().method, SwitchingMode::direct);
  scenario.prediction_horizon = 0.0;
  const AvoidanceSummary summary = simulate_avoidance(scenario).summary;
  EXPECT_FALSE(summary.collided);
  EXPECT_LT(summary.min_clearance_m, scenario.envelopes.d0 - 0.02);
  EXPECT_LT(summary.final_lateral_error_m, 0.02);
}

TEST_P(AvoidanceScenarioTest, SmoothSwitchingStaysClearForWiderDangerZones) {
  // A wider ξ₊ starts the avoidance earlier, when both tasks barely turn: escape must not be declared then
  // (it once was, with d+ = 1.3 m, and the robot drove into the obstacle).
  for (const double d_plus : {1.2, 1.3, 1.5}) {
    SCOPED_TRACE(d_plus);
    AvoidanceScenario scenario = thesis_avoidance_scenario(GetParam().method, SwitchingMode::smooth);
    scenario.envelopes.d_plus = d_plus;
    const AvoidanceSummary summary = simulate_avoidance(scenario).summary;
    EXPECT_FALSE(summary.collided);
    EXPECT_GE(summary.min_clearance_m, scenario.envelopes.d0 - 0.02);
    EXPECT_LT(summary.final_lateral_error_m, 0.02);
  }
}

TEST(AvoidanceSimulation, DirectSwitchingWithStrongRepulsionNeverEntersTheObstacle) {
  // With λ = 0 after escape the goal task points the robot back at the obstacle; re-arming must catch it.
  for (const double k2 : {0.2, 0.5}) {
    SCOPED_TRACE(k2);
    AvoidanceScenario scenario = thesis_avoidance_scenario(AvoidanceMethod::potential_field, SwitchingMode::direct);
    scenario.potential_field.k1 = 0.1;
    scenario.potential_field.k2 = k2;
    scenario.potential_field.k_angular = 3.0;
    const AvoidanceSummary summary = simulate_avoidance(scenario).summary;
    EXPECT_FALSE(summary.collided);
    EXPECT_TRUE(summary.went_round);
  }
}

TEST_P(AvoidanceScenarioTest, GoesRoundTheClosedSideOfTheThesisObstacle) {
  const AvoidanceSummary summary =
      simulate_avoidance(thesis_avoidance_scenario(GetParam().method, SwitchingMode::smooth)).summary;
  EXPECT_EQ(summary.direction, "counter-clockwise");
}

INSTANTIATE_TEST_SUITE_P(ThesisFigures, AvoidanceScenarioTest,
                         ::testing::Values(Case{AvoidanceMethod::path_following, "EnvelopeFollowing"},
                                           Case{AvoidanceMethod::potential_field, "PotentialField"}),
                         [](const ::testing::TestParamInfo<Case>& param_info) { return std::string(param_info.param.name); });

TEST(AvoidanceSimulation, TheSameScenarioGivesTheSameTrajectory) {
  const AvoidanceScenario scenario = thesis_avoidance_scenario(AvoidanceMethod::path_following, SwitchingMode::smooth);
  const AvoidanceRun a = simulate_avoidance(scenario);
  const AvoidanceRun b = simulate_avoidance(scenario);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  EXPECT_EQ(a.samples.back().pose.x, b.samples.back().pose.x);
  EXPECT_EQ(a.samples.back().pose.y, b.samples.back().pose.y);
}

TEST(AvoidanceSimulation, BadScenariosNameTheParameter) {
  AvoidanceScenario scenario;
  scenario.robot_radius = 0.7;
  EXPECT_THAT([&] { simulate_avoidance(scenario); },
              ThrowsMessage<ConfigError>(HasSubstr("avoidance.robot_radius: must be < d0 = 0.6 m (got 0.7)")));
  scenario = {};
  scenario.envelopes.d_plus = 0.5;
  EXPECT_THAT([&] { simulate_avoidance(scenario); }, ThrowsMessage<ConfigError>(HasSubstr("avoidance.d_plus")));
  scenario = {};
  scenario.sample_time = 0.0;
  EXPECT_THAT([&] { simulate_avoidance(scenario); },
              ThrowsMessage<ConfigError>(HasSubstr("avoidance.sample_time: must be > 0 (got 0)")));
  scenario = {};
  scenario.envelope_gains.k = -1.0;
  EXPECT_THAT([&] { simulate_avoidance(scenario); },
              ThrowsMessage<ConfigError>(HasSubstr("avoidance.envelope_gains.k: must be > 0")));
}

}  // namespace
}  // namespace vsnav::experiments
