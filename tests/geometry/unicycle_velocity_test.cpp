#include "vsnav/geometry/unicycle_velocity.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "support/random.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::geometry {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

Pose2 euler_integrate(Pose2 pose, const UnicycleVelocity& u, double dt, int substeps) {
  const double h = dt / substeps;
  for (int i = 0; i < substeps; ++i) {
    // Midpoint rule: second-order, so 20 000 substeps are accurate to ~1e-9 m over one step.
    const double mid = pose.theta + 0.5 * u.angular * h;
    pose.x += u.linear * h * std::cos(mid);
    pose.y += u.linear * h * std::sin(mid);
    pose.theta += u.angular * h;
  }
  pose.theta = wrap_angle(pose.theta);
  return pose;
}

TEST(IntegrateUnicycle, ExactStepAgreesWithFineNumericalIntegration) {
  testutil::Rng rng(11);
  for (int i = 0; i < testutil::property_cases(200); ++i) {
    SCOPED_TRACE(i);
    const Pose2 start{testutil::uniform(rng, -5, 5), testutil::uniform(rng, -5, 5), testutil::uniform(rng, -3, 3)};
    const UnicycleVelocity u{testutil::uniform(rng, -1, 1), testutil::uniform(rng, -3, 3)};
    const double dt = testutil::uniform(rng, 0.0, 1.0);
    const Pose2 exact = integrate_unicycle(start, u, dt);
    const Pose2 numeric = euler_integrate(start, u, dt, 20000);
    EXPECT_NEAR(exact.x, numeric.x, 1e-8);
    EXPECT_NEAR(exact.y, numeric.y, 1e-8);
    EXPECT_NEAR(angle_difference(exact.theta, numeric.theta), 0.0, 1e-9);
  }
}

TEST(IntegrateUnicycle, StraightStepMovesAlongTheHeading) {
  const Pose2 end = integrate_unicycle({1.0, 2.0, pi / 2.0}, {0.2, 0.0}, 0.1);
  EXPECT_NEAR(end.x, 1.0, 1e-15);
  EXPECT_NEAR(end.y, 2.02, 1e-15);
  EXPECT_NEAR(end.theta, pi / 2.0, 1e-15);
}

TEST(IntegrateUnicycle, FullTurnAtConstantCommandReturnsToTheStart) {
  // One full circle of radius υ/ω = 0.5 m: back at the start with the same heading.
  const Pose2 end = integrate_unicycle({0.3, -0.4, 0.2}, {0.5, 1.0}, 2.0 * pi);
  EXPECT_NEAR(end.x, 0.3, 1e-12);
  EXPECT_NEAR(end.y, -0.4, 1e-12);
  EXPECT_NEAR(angle_difference(end.theta, 0.2), 0.0, 1e-12);
}

TEST(IntegrateUnicycle, QuarterTurnEndsOnTheCircle) {
  // Left turn of radius 1 m from the origin heading +x: a quarter circle ends at (1, 1) heading +y.
  const Pose2 end = integrate_unicycle({0.0, 0.0, 0.0}, {1.0, 1.0}, pi / 2.0);
  EXPECT_NEAR(end.x, 1.0, 1e-12);
  EXPECT_NEAR(end.y, 1.0, 1e-12);
  EXPECT_NEAR(end.theta, pi / 2.0, 1e-12);
}

TEST(IntegrateUnicycle, NegativeTimeStepIsRejected) {
  EXPECT_THAT([] { integrate_unicycle({}, {0.1, 0.0}, -0.1); }, ThrowsMessage<InputError>(HasSubstr("time step")));
}

TEST(IntegrateUnicycle, ManySmallStepsEqualOneLargeStep) {
  testutil::Rng rng(2);
  for (int trial = 0; trial < testutil::property_cases(200); ++trial) {
    const UnicycleVelocity velocity{testutil::uniform(rng, -1.0, 1.0), testutil::uniform(rng, -2.0, 2.0)};
    const double dt = testutil::uniform(rng, 0.0, 3.0);
    Pose2 stepped{};
    for (int k = 0; k < 100; ++k) {
      stepped = integrate_unicycle(stepped, velocity, dt / 100.0);
    }
    const Pose2 once = integrate_unicycle(Pose2{}, velocity, dt);
    EXPECT_NEAR(stepped.x, once.x, 1e-9);
    EXPECT_NEAR(stepped.y, once.y, 1e-9);
    EXPECT_NEAR(angle_difference(stepped.theta, once.theta), 0.0, 1e-9);
  }
}

}  // namespace
}  // namespace vsnav::geometry
