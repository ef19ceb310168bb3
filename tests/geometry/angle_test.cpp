#include "vsnav/geometry/angle.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/random.hpp"

namespace vsnav::geometry {
namespace {

TEST(Angle, WrapKeepsTheAngleInRangeAndOnTheSameDirection) {
  vsnav::testutil::Rng rng(1);
  for (int i = 0; i < vsnav::testutil::property_cases(); ++i) {
    const double angle = vsnav::testutil::uniform(rng, -100.0, 100.0);
    const double wrapped = wrap_angle(angle);
    EXPECT_GE(wrapped, -pi);
    EXPECT_LE(wrapped, pi);
    EXPECT_NEAR(std::cos(wrapped), std::cos(angle), 1e-12);
    EXPECT_NEAR(std::sin(wrapped), std::sin(angle), 1e-12);
  }
}

TEST(Angle, DifferenceTakesTheShortWayRound) {
  EXPECT_NEAR(angle_difference(deg_to_rad(170.0), deg_to_rad(-170.0)), deg_to_rad(-20.0), 1e-12);
  EXPECT_NEAR(angle_difference(deg_to_rad(-170.0), deg_to_rad(170.0)), deg_to_rad(20.0), 1e-12);
  EXPECT_NEAR(angle_difference(0.3, 0.1), 0.2, 1e-15);
}

TEST(Angle, DegreesAndRadiansConvert) {
  EXPECT_DOUBLE_EQ(deg_to_rad(180.0), pi);
  EXPECT_DOUBLE_EQ(rad_to_deg(pi / 2.0), 90.0);
}

}  // namespace
}  // namespace vsnav::geometry
