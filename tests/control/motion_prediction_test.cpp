#include "vsnav/control/motion_prediction.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "vsnav/error.hpp"

namespace vsnav::control {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Distance to the wall y = 1.
double to_wall(const geometry::Pose2& p) { return 1.0 - p.y; }

TEST(PredictMinDistance, StraightAtAWallComesAsCloseAsTheHorizonAllows) {
  const auto straight = [](const geometry::Pose2&) { return geometry::UnicycleVelocity{0.2, 0.0}; };
  // 10 steps of 0.1 s at 0.2 m/s (already moving): 0.2 m nearer.
  const double d = predict_min_distance({0.0, 0.0, M_PI / 2}, {0.2, 0.0}, straight, to_wall, VelocityLimits{}, 0.1, 10);
  EXPECT_NEAR(d, 0.8, 1e-9);
}

TEST(PredictMinDistance, HonoursTheAccelerationLimitsOfTheBase) {
  // Turning away from the wall at once is impossible: ω ramps up at 4 rad/s², so a hard turn still gets closer
  // than an instantaneous one would.
  const auto turn_away = [](const geometry::Pose2&) { return geometry::UnicycleVelocity{0.2, -2.0}; };
  const double limited =
      predict_min_distance({0.0, 0.0, M_PI / 2}, {0.2, 0.0}, turn_away, to_wall, VelocityLimits{}, 0.1, 30);
  VelocityLimits instant;
  instant.max_angular_acceleration = 1e6;
  const double unlimited = predict_min_distance({0.0, 0.0, M_PI / 2}, {0.2, 0.0}, turn_away, to_wall, instant, 0.1, 30);
  EXPECT_LT(limited, unlimited - 0.01);
  EXPECT_NEAR(unlimited, 0.9, 1e-3);  // a circle of radius υ/ω = 0.1 m from the start
}

TEST(PredictMinDistance, RejectsABadStepOrHorizon) {
  const auto stay = [](const geometry::Pose2&) { return geometry::UnicycleVelocity{}; };
  EXPECT_THAT([&] { predict_min_distance({}, {}, stay, to_wall, VelocityLimits{}, 0.0, 5); },
              ThrowsMessage<InputError>(HasSubstr("dt must be > 0")));
  EXPECT_THAT([&] { predict_min_distance({}, {}, stay, to_wall, VelocityLimits{}, 0.1, 0); },
              ThrowsMessage<InputError>(HasSubstr("horizon must be >= 1")));
}

}  // namespace
}  // namespace vsnav::control
