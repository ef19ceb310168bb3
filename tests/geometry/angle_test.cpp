#include "vsnav/geometry/angle.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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

TEST(Angle, FastAtan2IsWithinItsErrorBoundEverywhere) {
  vsnav::testutil::Rng rng(2);
  double worst = 0.0;
  for (int i = 0; i < vsnav::testutil::property_cases(100000); ++i) {
    const double angle = vsnav::testutil::uniform(rng, -pi, pi);
    const double length = std::pow(10.0, vsnav::testutil::uniform(rng, -6.0, 6.0));
    const double x = length * std::cos(angle);
    const double y = length * std::sin(angle);
    worst = std::max(worst, std::abs(fast_atan2(y, x) - std::atan2(y, x)));
  }
  EXPECT_LT(worst, 1.2e-5);
  EXPECT_GT(worst, 1e-7);  // it is an approximation: the test would notice std::atan2 in its place
  EXPECT_EQ(fast_atan2(0.0, 0.0), 0.0);
  EXPECT_NEAR(fast_atan2(1.0, 0.0), 0.5 * pi, 1.2e-5);
  EXPECT_NEAR(fast_atan2(-1.0, 0.0), -0.5 * pi, 1.2e-5);
  EXPECT_NEAR(fast_atan2(0.0, -1.0), pi, 1.2e-5);
  EXPECT_NEAR(fast_atan2(1.0, 1.0), 0.25 * pi, 1.2e-5);
  EXPECT_TRUE(std::isnan(fast_atan2(std::nan(""), 1.0)));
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
