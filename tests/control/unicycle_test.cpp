#include "vsnav/control/unicycle.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "support/random.hpp"
#include "vsnav/error.hpp"

namespace vsnav::control {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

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
