#include "vsnav/control/path_following.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "support/random.hpp"
#include "vsnav/control/unicycle.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/cubic_bspline.hpp"

namespace vsnav::control {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using geometry::PathError;
using geometry::Pose2;

constexpr double kSampleTime = 0.1;  // [s] THESIS §5's T_s

TEST(PathFollowing, OnThePathTurnsAtTheRateThatKeepsItThere) {
  EXPECT_NEAR(path_following_omega(0.2, {0.0, 0.0, 0.5}, {}), 0.2 * 0.5, 1e-15);  // ω = υχ
  EXPECT_NEAR(path_following_omega(0.2, {0.0, 0.0, 0.0}, {}), 0.0, 1e-15);
}

TEST(PathFollowing, SteersTowardsThePath) {
  EXPECT_LT(path_following_omega(0.2, {0.5, 0.0, 0.0}, {}), 0.0);   // left of the path: turn right
  EXPECT_GT(path_following_omega(0.2, {-0.5, 0.0, 0.0}, {}), 0.0);  // right: turn left
  EXPECT_LT(path_following_omega(0.2, {0.0, 0.3, 0.0}, {}), 0.0);   // heading left of the path: turn right
}

TEST(PathFollowing, ConvergesOntoRandomLinesFromRandomErrors) {
  testutil::Rng rng(21);
  const PathFollowingGains gains{1.0};
  for (int i = 0; i < testutil::property_cases(100); ++i) {
    SCOPED_TRACE(i);
    const Eigen::Vector2d point = testutil::random_point(rng, 3.0);
    const double direction = testutil::uniform(rng, -geometry::pi, geometry::pi);
    const Eigen::Vector2d unit(std::cos(direction), std::sin(direction));
    const Eigen::Vector2d normal(-unit.y(), unit.x());
    const double offset = testutil::uniform(rng, -2.0, 2.0);
    const double alpha = testutil::uniform(rng, -1.2, 1.2);
    Pose2 pose{point.x() + offset * normal.x(), point.y() + offset * normal.y(), direction + alpha};
    const double v = 0.3;
    PathError e{};
    for (int step = 0; step < 1200; ++step) {
      e = geometry::path_error(geometry::project_on_line(pose.translation(), point, unit), pose.theta);
      pose = integrate_unicycle(pose, {v, path_following_omega(v, e, gains)}, kSampleTime);
    }
    EXPECT_LT(std::abs(e.lateral_distance), 0.01);
    EXPECT_LT(std::abs(e.heading_error), 0.01);
  }
}

TEST(PathFollowing, ConvergesOntoABSplineFromRandomErrors) {
  // An S-shaped spline (both signs of curvature, radius ≥ ~1.5 m) followed at the thesis's υ = 0.2 m/s.
  const std::array<Eigen::Vector2d, 8> points{Eigen::Vector2d{0, 0}, {3, 1}, {6, 0}, {9, -1}, {12, 0}, {15, 1}, {18, 0},
                                              {24, 0}};
  const geometry::CubicBSpline path(points);
  testutil::Rng rng(8);
  for (int i = 0; i < testutil::property_cases(30); ++i) {
    SCOPED_TRACE(i);
    Pose2 pose{testutil::uniform(rng, -1.0, 0.0), testutil::uniform(rng, -1.0, 1.0), testutil::uniform(rng, -0.8, 1.2)};
    const double v = 0.2;
    double worst_late_distance = 0.0;
    for (int step = 0; step < 1000; ++step) {
      const PathError e = geometry::path_error(path.project(pose.translation()), pose.theta);
      // The slow mode of the linearized loop decays at ≈ υ/2.6 per second for k = 1 (s² + υ(1 + 2k)s + υ²k):
      // after 14 m the start error is gone and what is left is the lag behind the changing curvature.
      if (step > 700) {
        worst_late_distance = std::max(worst_late_distance, std::abs(e.lateral_distance));
      }
      pose = integrate_unicycle(pose, {v, path_following_omega(v, e, {})}, kSampleTime);
    }
    EXPECT_LT(worst_late_distance, 0.01);
  }
}

TEST(PathFollowing, NonPositiveGainIsAConfigErrorNamingTheRange) {
  EXPECT_THAT([] { path_following_omega(0.2, {}, {0.0}); },
              ThrowsMessage<ConfigError>(HasSubstr("path_following.k: must be > 0 (got 0)")));
  EXPECT_THAT([] { validate(PathFollowingGains{-1.0}, "avoidance.path"); },
              ThrowsMessage<ConfigError>(HasSubstr("avoidance.path.k: must be > 0")));
}

}  // namespace
}  // namespace vsnav::control
