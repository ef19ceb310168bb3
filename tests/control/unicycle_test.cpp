#include "vsnav/control/unicycle.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "support/random.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::control {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using geometry::Pose2;

Pose2 euler_integrate(Pose2 pose, const geometry::UnicycleVelocity& u, double dt, int substeps) {
  const double h = dt / substeps;
  for (int i = 0; i < substeps; ++i) {
    // Midpoint rule: second-order, so 20 000 substeps are accurate to ~1e-9 m over one step.
    const double mid = pose.theta + 0.5 * u.angular * h;
    pose.x += u.linear * h * std::cos(mid);
    pose.y += u.linear * h * std::sin(mid);
    pose.theta += u.angular * h;
  }
  pose.theta = geometry::wrap_angle(pose.theta);
  return pose;
}

TEST(Unicycle, ExactStepAgreesWithFineNumericalIntegration) {
  testutil::Rng rng(11);
  for (int i = 0; i < testutil::property_cases(200); ++i) {
    SCOPED_TRACE(i);
    const Pose2 start{testutil::uniform(rng, -5, 5), testutil::uniform(rng, -5, 5), testutil::uniform(rng, -3, 3)};
    const geometry::UnicycleVelocity u{testutil::uniform(rng, -1, 1), testutil::uniform(rng, -3, 3)};
    const double dt = testutil::uniform(rng, 0.0, 1.0);
    const Pose2 exact = integrate_unicycle(start, u, dt);
    const Pose2 numeric = euler_integrate(start, u, dt, 20000);
    EXPECT_NEAR(exact.x, numeric.x, 1e-8);
    EXPECT_NEAR(exact.y, numeric.y, 1e-8);
    EXPECT_NEAR(geometry::angle_difference(exact.theta, numeric.theta), 0.0, 1e-9);
  }
}

TEST(Unicycle, StraightStepMovesAlongTheHeading) {
  const Pose2 end = integrate_unicycle({1.0, 2.0, geometry::pi / 2.0}, {0.2, 0.0}, 0.1);
  EXPECT_NEAR(end.x, 1.0, 1e-15);
  EXPECT_NEAR(end.y, 2.02, 1e-15);
  EXPECT_NEAR(end.theta, geometry::pi / 2.0, 1e-15);
}

TEST(Unicycle, FullTurnAtConstantCommandReturnsToTheStart) {
  // One full circle of radius υ/ω = 0.5 m: back at the start with the same heading.
  const Pose2 end = integrate_unicycle({0.3, -0.4, 0.2}, {0.5, 1.0}, 2.0 * geometry::pi);
  EXPECT_NEAR(end.x, 0.3, 1e-12);
  EXPECT_NEAR(end.y, -0.4, 1e-12);
  EXPECT_NEAR(geometry::angle_difference(end.theta, 0.2), 0.0, 1e-12);
}

TEST(Unicycle, QuarterTurnEndsOnTheCircle) {
  // Left turn of radius 1 m from the origin heading +x: a quarter circle ends at (1, 1) heading +y.
  const Pose2 end = integrate_unicycle({0.0, 0.0, 0.0}, {1.0, 1.0}, geometry::pi / 2.0);
  EXPECT_NEAR(end.x, 1.0, 1e-12);
  EXPECT_NEAR(end.y, 1.0, 1e-12);
  EXPECT_NEAR(end.theta, geometry::pi / 2.0, 1e-12);
}

TEST(Unicycle, NegativeTimeStepIsRejected) {
  EXPECT_THAT([] { integrate_unicycle({}, {0.1, 0.0}, -0.1); }, ThrowsMessage<InputError>(HasSubstr("time step")));
}

TEST(VelocityLimits, BoundsSpeedAndAccelerationFromRandomCommands) {
  const VelocityLimits limits{0.5, 1.0, 0.8, 2.0};
  const double dt = 0.1;
  testutil::Rng rng(5);
  geometry::UnicycleVelocity previous{};
  for (int i = 0; i < testutil::property_cases(1000); ++i) {
    const geometry::UnicycleVelocity desired{testutil::uniform(rng, -2, 2), testutil::uniform(rng, -5, 5)};
    const geometry::UnicycleVelocity applied = limit_command(desired, previous, limits, dt);
    EXPECT_LE(std::abs(applied.linear), limits.max_linear_speed + 1e-12);
    EXPECT_LE(std::abs(applied.angular), limits.max_angular_speed + 1e-12);
    EXPECT_LE(std::abs(applied.linear - previous.linear), limits.max_linear_acceleration * dt + 1e-12);
    EXPECT_LE(std::abs(applied.angular - previous.angular), limits.max_angular_acceleration * dt + 1e-12);
    previous = applied;
  }
}

TEST(VelocityLimits, ReachableCommandPassesUnchanged) {
  const geometry::UnicycleVelocity applied = limit_command({0.2, 0.3}, {0.19, 0.25}, VelocityLimits{}, 0.1);
  EXPECT_DOUBLE_EQ(applied.linear, 0.2);
  EXPECT_DOUBLE_EQ(applied.angular, 0.3);
}

TEST(VelocityLimits, NonPositiveBoundIsAConfigErrorNamingIt) {
  VelocityLimits limits;
  limits.max_angular_acceleration = 0.0;
  EXPECT_THAT([&] { validate(limits); },
              ThrowsMessage<ConfigError>(HasSubstr("velocity_limits.max_angular_acceleration: must be > 0")));
  EXPECT_THAT([&] { limit_command({}, {}, limits, 0.1); }, ThrowsMessage<ConfigError>(HasSubstr("> 0")));
}

}  // namespace
}  // namespace vsnav::control
