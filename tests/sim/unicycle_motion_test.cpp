#include "vsnav/sim/unicycle_motion.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "vsnav/error.hpp"

namespace {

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

}  // namespace
