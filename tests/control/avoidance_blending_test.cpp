#include "vsnav/control/avoidance_blending.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "support/random.hpp"
#include "vsnav/error.hpp"

namespace vsnav::control {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const AvoidanceEnvelopes kEnvelopes{0.6, 1.1};
constexpr auto kCcw = Circumnavigation::counter_clockwise;
constexpr auto kCw = Circumnavigation::clockwise;

TEST(EscapeCondition, CounterClockwiseEscapesWhenTheGoalTurnsRightOfTheAvoidance) {
  EXPECT_TRUE(escape_condition(kCcw, -0.1, 0.2));
  EXPECT_FALSE(escape_condition(kCcw, 0.3, 0.2));
}

TEST(EscapeCondition, ClockwiseEscapesWhenTheGoalTurnsLeftOfTheAvoidance) {
  EXPECT_TRUE(escape_condition(kCw, 0.1, -0.2));
  EXPECT_FALSE(escape_condition(kCw, -0.3, -0.2));
}

TEST(Blend, IsTheConvexCombinationOfEquation212) {
  const geometry::UnicycleVelocity mixed = blend({0.2, 1.0}, {0.4, -1.0}, 0.25);
  EXPECT_DOUBLE_EQ(mixed.linear, 0.25);
  EXPECT_DOUBLE_EQ(mixed.angular, 0.5);
  EXPECT_THAT([] { blend({}, {}, 1.5); }, ThrowsMessage<InputError>(HasSubstr("lambda must be in [0, 1]")));
}

TEST(AvoidanceBlender, DirectSwitchingIsOneInsideD0UntilEscapeThenZero) {
  AvoidanceBlender blender(kEnvelopes, SwitchingMode::direct);
  EXPECT_EQ(blender.update(0.9, kCcw, 0.0, -0.5).lambda, 0.0);  // between d0 and d+: not yet
  const auto inside = blender.update(0.55, kCcw, 0.0, -0.5);    // goal pushes in: no escape
  EXPECT_EQ(inside.lambda, 1.0);
  EXPECT_FALSE(inside.escaped);
  const auto escaped = blender.update(0.58, kCcw, -0.6, -0.5);
  EXPECT_TRUE(escaped.escaped);
  EXPECT_EQ(escaped.lambda, 0.0);
  EXPECT_EQ(blender.update(0.59, kCcw, -0.6, -0.5).lambda, 0.0);  // escape is kept while it holds
}

TEST(AvoidanceBlender, DirectSwitchingStartsEarlyOnAPredictedEntryAndStaysAtOneUntilEscape) {
  AvoidanceBlender blender(kEnvelopes, SwitchingMode::direct);
  EXPECT_EQ(blender.update(1.2, kCcw, 0.0, -0.5, true).lambda, 0.0);  // outside ξ₊: no prediction counts
  EXPECT_EQ(blender.update(0.9, kCcw, 0.0, -0.5, false).lambda, 0.0);
  const auto early = blender.update(0.85, kCcw, 0.0, -0.5, true);    // entry predicted: switch now
  EXPECT_EQ(early.lambda, 1.0);
  EXPECT_TRUE(early.avoiding);
  EXPECT_EQ(blender.update(0.7, kCcw, 0.0, -0.5).lambda, 1.0);  // latched between d0 and d+
  EXPECT_EQ(blender.update(0.62, kCcw, -0.6, -0.5).lambda, 0.0);  // escape
}

TEST(AvoidanceBlender, SmoothSwitchingIgnoresThePrediction) {
  AvoidanceBlender blender(kEnvelopes, SwitchingMode::smooth);
  EXPECT_NEAR(blender.update(0.85, kCcw, 0.0, -0.5, true).lambda, 0.5, 1e-12);
}

TEST(AvoidanceBlender, EscapeIsCancelledWhenTheGoalTaskPushesInCloserThanAtEscape) {
  for (const SwitchingMode mode : {SwitchingMode::direct, SwitchingMode::smooth}) {
    AvoidanceBlender blender(kEnvelopes, mode);
    blender.update(0.55, kCcw, 0.0, -0.5);
    EXPECT_TRUE(blender.update(0.58, kCcw, -0.6, -0.5).escaped);
    EXPECT_TRUE(blender.update(0.62, kCcw, 0.5, -0.5).escaped);  // pushes in, but farther than at escape
    const auto again = blender.update(0.5, kCcw, 0.5, -0.5);     // closer than d_e = 0.58, pushing in
    EXPECT_FALSE(again.escaped);
    EXPECT_EQ(again.lambda, 1.0);
  }
}

TEST(AvoidanceBlender, EscapeIsNeitherJudgedNorCancelledWhileTheRobotFacesAgainstTheWayRound) {
  AvoidanceBlender blender(kEnvelopes, SwitchingMode::smooth);
  // Just turned round to go counter-clockwise, the obstacle still on its right: the goal task's turn right of the
  // avoidance's is eq. 2.15's escape the wrong way round.
  EXPECT_EQ(blender.update(0.4, kCcw, -1.0, 0.9, false, false).lambda, 1.0);
  EXPECT_FALSE(blender.escape_distance().has_value());
  const auto turned = blender.update(0.4, kCcw, -1.0, 0.9, false, true);  // along the way round: it is one
  EXPECT_TRUE(turned.escaped);
  // Escaped, then facing against the way round closer than at escape with the goal pushing in: kept.
  EXPECT_TRUE(blender.update(0.35, kCcw, 1.0, 0.5, false, false).escaped);
  EXPECT_FALSE(blender.update(0.35, kCcw, 1.0, 0.5, false, true).escaped);
}

TEST(AvoidanceBlender, SmoothSwitchingRampsBetweenDPlusAndD0) {
  AvoidanceBlender blender(kEnvelopes, SwitchingMode::smooth);
  EXPECT_EQ(blender.update(1.2, kCcw, 0.0, -0.5).lambda, 0.0);
  EXPECT_NEAR(blender.update(0.85, kCcw, 0.0, -0.5).lambda, 0.5, 1e-12);  // (1.1 − 0.85)/(1.1 − 0.6)
  EXPECT_EQ(blender.update(0.5, kCcw, 0.0, -0.5).lambda, 1.0);
}

TEST(AvoidanceBlender, CapturesTheEscapeDistanceSoThatLambdaIsContinuous) {
  AvoidanceBlender blender(kEnvelopes, SwitchingMode::smooth, 0.02);
  blender.update(0.55, kCcw, 0.0, -0.5);
  const auto at_escape = blender.update(0.58, kCcw, -0.6, -0.5);
  ASSERT_TRUE(blender.escape_distance().has_value());
  EXPECT_NEAR(*blender.escape_distance(), 0.58, 1e-12);  // inside ξ₀: the thesis's d_e = |δ_obs|
  EXPECT_NEAR(at_escape.lambda, 1.0 - 0.02, 1e-12);      // continuous up to one release step
  // Far enough out, eq. 2.14 with d_e is below the release ramp and decides.
  EXPECT_NEAR(blender.update(0.95, kCcw, -0.6, -0.5).lambda, (1.1 - 0.95) / (1.1 - 0.58), 1e-12);

  AvoidanceBlender ramp(kEnvelopes, SwitchingMode::smooth, 0.02);
  ramp.update(0.5, kCcw, 0.0, -0.5);                               // on ξ₀: full control
  const double before = ramp.update(0.8, kCcw, 0.0, -0.5).lambda;  // 0.6
  const double after = ramp.update(0.8, kCcw, -0.9, -0.5).lambda;  // escape in the ramp: d_e = d0
  EXPECT_NEAR(*ramp.escape_distance(), kEnvelopes.d0, 1e-12);
  EXPECT_NEAR(after, before - 0.02, 1e-12);
}

TEST(AvoidanceBlender, LooksForEscapeOnlyAfterTheAvoidanceHadFullControl) {
  AvoidanceBlender blender(kEnvelopes, SwitchingMode::smooth);
  const auto entering = blender.update(1.05, kCcw, 0.0, 0.001);  // eq. 2.15 holds, but λ = 0.1 only (< 0.9)
  EXPECT_FALSE(entering.escaped);
  EXPECT_NEAR(blender.update(0.85, kCcw, -0.5, 0.0).lambda, 0.5, 1e-12);
  EXPECT_FALSE(blender.escape_distance().has_value());
  EXPECT_EQ(blender.update(0.59, kCcw, 0.5, 0.0).lambda, 1.0);  // the goal task pushes in: no escape
  EXPECT_TRUE(blender.update(0.59, kCcw, -0.5, 0.0).escaped);
}

TEST(AvoidanceBlender, HandsOverToTheGoalTaskAfterEscapeEvenOnTheEnvelope) {
  // A robot that stays on ξ₀ after escape: eq. 2.14 alone would keep λ = 1 there.
  AvoidanceBlender blender(kEnvelopes, SwitchingMode::smooth, 0.02);
  blender.update(0.6, kCw, 0.0, 0.0);
  double previous = blender.update(0.6, kCw, 0.0, 0.0).lambda;
  EXPECT_EQ(previous, 1.0);
  int updates = 0;
  for (; updates < 100 && previous > 0.0; ++updates) {
    const double lambda = blender.update(0.6, kCw, 0.5, 0.0).lambda;  // escaped: goal turns away (left)
    EXPECT_LE(previous - lambda, 0.02 + 1e-12);
    EXPECT_LE(lambda, previous);
    previous = lambda;
  }
  EXPECT_EQ(previous, 0.0);
  EXPECT_EQ(updates, 50);
}

TEST(AvoidanceBlender, KeepsTheWayRoundUntilTheObstacleIsLeft) {
  AvoidanceBlender blender(kEnvelopes, SwitchingMode::smooth);
  blender.update(1.0, kCw, 0.0, 0.5);
  EXPECT_EQ(blender.update(0.7, kCcw, 0.0, 0.5).direction, kCw);
  EXPECT_FALSE(blender.update(1.2, kCcw, 0.0, 0.5).avoiding);  // left behind
  EXPECT_EQ(blender.update(1.0, kCcw, 0.0, -0.5).direction, kCcw);  // a new avoidance chooses again
  EXPECT_FALSE(blender.escape_distance().has_value());
}

TEST(AvoidanceBlender, SmoothLambdaStaysInRangeAndChangesNoFasterThanTheDistance) {
  testutil::Rng rng(17);
  for (int trial = 0; trial < testutil::property_cases(50); ++trial) {
    SCOPED_TRACE(trial);
    AvoidanceBlender blender(kEnvelopes, SwitchingMode::smooth);
    double distance = testutil::uniform(rng, 0.3, 1.5);
    double previous_lambda = blender.update(distance, kCcw, 0.0, 0.0).lambda;
    double previous_distance = distance;
    bool previous_escaped = false;
    for (int step = 0; step < 400; ++step) {
      distance = std::clamp(distance + testutil::uniform(rng, -0.02, 0.02), 0.05, 1.6);
      const double goal_omega = testutil::uniform(rng, -1.0, 1.0);
      const double avoidance_omega = testutil::uniform(rng, -1.0, 1.0);
      const auto decision = blender.update(distance, kCcw, goal_omega, avoidance_omega);
      ASSERT_GE(decision.lambda, 0.0);
      ASSERT_LE(decision.lambda, 1.0);
      if (previous_escaped && decision.avoiding && !decision.escaped) {
        // Re-armed (closer than at escape, pushed in again): back to eq. 2.14 before escape, a jump by design.
        EXPECT_NEAR(decision.lambda,
                    std::clamp((kEnvelopes.d_plus - distance) / (kEnvelopes.d_plus - kEnvelopes.d0), 0.0, 1.0), 1e-12);
      } else {
        // Slope of λ in |δ_obs| is at most 1/(d+ − d0) before escape and 1/(d+ − d_e) ≤ 1/(d+ − d0) after it,
        // where the release ramp may lower it by one step more; a new avoidance starts from λ = 0 at d+.
        EXPECT_LE(std::abs(decision.lambda - previous_lambda),
                  std::abs(distance - previous_distance) / (kEnvelopes.d_plus - kEnvelopes.d0) + 0.02 + 1e-12);
      }
      previous_lambda = decision.lambda;
      previous_distance = distance;
      previous_escaped = decision.escaped;
    }
  }
}

TEST(AvoidanceBlender, SwitchingModeByNameRejectsUnknownNames) {
  EXPECT_EQ(switching_mode_from_name("smooth"), SwitchingMode::smooth);
  EXPECT_EQ(name_of(SwitchingMode::direct), "direct");
  EXPECT_THAT([] { switching_mode_from_name("soft"); },
              ThrowsMessage<ConfigError>(HasSubstr("unknown switching mode 'soft' (allowed: direct, smooth)")));
}

TEST(AvoidanceBlender, BadParametersAreRejectedAtConstruction) {
  EXPECT_THAT([] { AvoidanceBlender(AvoidanceEnvelopes{0.8, 0.5}, SwitchingMode::smooth); },
              ThrowsMessage<ConfigError>(HasSubstr("d_plus: must be > d0")));
  EXPECT_THAT([] { AvoidanceBlender(kEnvelopes, SwitchingMode::smooth, 0.0); },
              ThrowsMessage<ConfigError>(HasSubstr("avoidance.release_step: must be in (0, 1]")));
}

}  // namespace
}  // namespace vsnav::control
