#include "vsnav/sim/unicycle_motion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "support/random.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"

namespace {

using vsnav::geometry::Pose2;
using vsnav::sim::integrate_unicycle;
using vsnav::geometry::UnicycleVelocity;

TEST(ClampVelocity, LimitsEachComponentToItsMaximum) {
  const vsnav::sim::MotionLimits limits{0.4, 1.0};
  const auto clamped = vsnav::sim::clamp_velocity({1.0, -3.0}, limits);
  EXPECT_EQ(clamped.linear, 0.4);
  EXPECT_EQ(clamped.angular, -1.0);
  const auto inside = vsnav::sim::clamp_velocity({-0.2, 0.5}, limits);
  EXPECT_EQ(inside.linear, -0.2);
  EXPECT_EQ(inside.angular, 0.5);
  EXPECT_THROW(vsnav::sim::clamp_velocity({std::nan(""), 0.0}, limits), vsnav::InputError);
}

TEST(IntegrateUnicycle, AFullTurnAtConstantVelocityReturnsToTheStart) {
  const Pose2 start{1.0, 2.0, 0.5};
  const Pose2 end = integrate_unicycle(start, {0.3, 0.2}, 2.0 * vsnav::geometry::pi / 0.2);
  EXPECT_NEAR(end.x, start.x, 1e-12);
  EXPECT_NEAR(end.y, start.y, 1e-12);
  EXPECT_NEAR(vsnav::geometry::angle_difference(end.theta, start.theta), 0.0, 1e-12);
}

TEST(IntegrateUnicycle, AQuarterTurnEndsOnTheCircleOfRadiusVOverOmega) {
  // υ/ω = 2 m: starting at the origin heading +x, a quarter turn left ends at (2, 2) heading +y.
  const Pose2 end = integrate_unicycle(Pose2{}, {1.0, 0.5}, vsnav::geometry::pi);
  EXPECT_NEAR(end.x, 2.0, 1e-12);
  EXPECT_NEAR(end.y, 2.0, 1e-12);
  EXPECT_NEAR(end.theta, 0.5 * vsnav::geometry::pi, 1e-12);
}

TEST(IntegrateUnicycle, ManySmallStepsEqualOneLargeStep) {
  vsnav::testutil::Rng rng(2);
  for (int trial = 0; trial < vsnav::testutil::property_cases(200); ++trial) {
    const UnicycleVelocity velocity{vsnav::testutil::uniform(rng, -1.0, 1.0), vsnav::testutil::uniform(rng, -2.0, 2.0)};
    const double dt = vsnav::testutil::uniform(rng, 0.0, 3.0);
    Pose2 stepped{};
    for (int k = 0; k < 100; ++k) {
      stepped = integrate_unicycle(stepped, velocity, dt / 100.0);
    }
    const Pose2 once = integrate_unicycle(Pose2{}, velocity, dt);
    EXPECT_NEAR(stepped.x, once.x, 1e-9);
    EXPECT_NEAR(stepped.y, once.y, 1e-9);
    EXPECT_NEAR(vsnav::geometry::angle_difference(stepped.theta, once.theta), 0.0, 1e-9);
  }
}

TEST(IntegrateUnicycle, StraightLineWhenNotTurning) {
  const Pose2 end = integrate_unicycle(Pose2{0.0, 0.0, vsnav::geometry::pi / 2}, {0.5, 0.0}, 4.0);
  EXPECT_NEAR(end.x, 0.0, 1e-12);
  EXPECT_NEAR(end.y, 2.0, 1e-12);
  EXPECT_THROW(integrate_unicycle(Pose2{}, {0.5, 0.0}, -1.0), vsnav::InputError);
}

}  // namespace
