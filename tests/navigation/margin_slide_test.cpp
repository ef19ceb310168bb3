#include "vsnav/navigation/margin_slide.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>

#include "vsnav/geometry/angle.hpp"

namespace {

using vsnav::geometry::angle_difference;
using vsnav::geometry::pi;
using vsnav::geometry::Pose2;
using vsnav::navigation::margin_slide_angular;
using vsnav::navigation::MarginSlideParams;

// The margin of the default robot: radius 0.25 m + safety.min_clearance 0.1 m.
const MarginSlideParams kParams{.margin = 0.35, .band = 0.03, .gain = 2.0};

// The robot at the origin heading 10° left of the way round (east), a wall point 0.36 m away 40° to its left: inside
// the band, the law (ω > 0) turning it further towards the wall.
TEST(MarginSlide, WithinTheBandTheLawsTurnIntoThePointBecomesATurnAlongIt) {
  const Pose2 robot{0.0, 0.0, 10.0 * pi / 180.0};
  const Eigen::Vector2d point = 0.36 * Eigen::Vector2d(std::cos(50.0 * pi / 180.0), std::sin(50.0 * pi / 180.0));
  const std::optional<double> angular = margin_slide_angular(robot, point, 0.0, 0.3, kParams);
  ASSERT_TRUE(angular.has_value());
  // Along the point is at right angles to it: 50° − 90° = −40°, 50° right of the heading.
  EXPECT_NEAR(*angular, 2.0 * (-50.0 * pi / 180.0), 1e-9);
}

TEST(MarginSlide, ALawTurningAwayFromThePointIsLeftAsItIs) {
  const Pose2 robot{0.0, 0.0, 0.0};
  const Eigen::Vector2d point(0.2, 0.25);  // 0.32 m away on the left
  EXPECT_FALSE(margin_slide_angular(robot, point, 0.0, -0.3, kParams).has_value());
  EXPECT_TRUE(margin_slide_angular(robot, point, 0.0, 0.3, kParams).has_value());
}

TEST(MarginSlide, APointBeyondTheBandOrBehindTheRobotIsLeftAsItIs) {
  const Pose2 robot{0.0, 0.0, 0.0};
  const auto acts_for = [&](const Eigen::Vector2d& point) {
    return margin_slide_angular(robot, point, 0.0, 0.3, kParams).has_value();
  };
  EXPECT_FALSE(acts_for({0.27, 0.28}));  // 0.389 m: beyond
  EXPECT_TRUE(acts_for({0.25, 0.26}));   // 0.361 m: within
  EXPECT_FALSE(acts_for({-0.05, 0.3}));  // behind the axle
}

TEST(MarginSlide, ABandOfZeroNeverActs) {
  MarginSlideParams params = kParams;
  params.band = 0.0;
  // 0.28 m away, inside the margin.
  EXPECT_FALSE(margin_slide_angular(Pose2{}, {0.2, 0.2}, 0.0, 0.3, params).has_value());
}

TEST(MarginSlide, NotWhileTheRobotHeadsFarFromTheWayRoundItIsTurningRound) {
  const Eigen::Vector2d point(0.2, 0.25);
  EXPECT_TRUE(margin_slide_angular(Pose2{0.0, 0.0, 0.0}, point, 0.7, 0.3, kParams).has_value());
  EXPECT_FALSE(margin_slide_angular(Pose2{0.0, 0.0, 0.0}, point, 0.8, 0.3, kParams).has_value());
  EXPECT_FALSE(margin_slide_angular(Pose2{0.0, 0.0, 0.0}, point, pi, 0.3, kParams).has_value());
}

TEST(MarginSlide, NotWhereSlidingAlongThePointWouldGoBackAgainstTheWayRound) {
  // A point nearly straight ahead on the left (0.1 rad): along it, on the heading's side, is 0.1 − π/2 ≈ −84°,
  // which agrees with a way round at −0.7 rad but not with one at +0.7 rad (both within 45° of the heading).
  const Eigen::Vector2d ahead = 0.34 * Eigen::Vector2d(std::cos(0.1), std::sin(0.1));
  const std::optional<double> angular = margin_slide_angular(Pose2{}, ahead, -0.7, 0.3, kParams);
  ASSERT_TRUE(angular.has_value());
  EXPECT_NEAR(*angular, 2.0 * (0.1 - 0.5 * pi), 1e-9);
  EXPECT_FALSE(margin_slide_angular(Pose2{}, ahead, 0.7, 0.3, kParams).has_value());
}

// Over many poses: whenever it acts, the slide turns the robot away from the point, by gain × the angle to the
// direction along it (under π/2), and the robot moving 0.1 s at 0.2 m/s under it comes no nearer the point than the
// law would take it.
TEST(MarginSlide, WheneverItActsItTurnsAwayFromThePointToTheDirectionAlongIt) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> angle(-pi, pi);
  std::uniform_real_distribution<double> distance(0.25, 0.4);
  std::uniform_real_distribution<double> law(-1.0, 1.0);
  int acted = 0;
  for (int k = 0; k < 2000; ++k) {
    const Pose2 robot{0.0, 0.0, angle(random)};
    const double bearing = angle(random);
    const Eigen::Vector2d point = distance(random) * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
    const double way_round = robot.theta + 0.5 * angle(random);
    const double law_angular = law(random);
    const std::optional<double> angular =
        margin_slide_angular(robot, point, way_round, law_angular, kParams);
    if (!angular) {
      continue;
    }
    ++acted;
    const double point_side = angle_difference(bearing, robot.theta);
    EXPECT_LT(*angular * point_side, 0.0) << k;
    EXPECT_LE(std::abs(*angular), kParams.gain * 0.5 * pi + 1e-9) << k;
    const auto after = [&](double omega) {
      return (vsnav::geometry::unicycle_motion(robot, 0.2, omega, 0.1).translation() - point).norm();
    };
    EXPECT_GE(after(*angular), after(law_angular) - 1e-9) << k;
  }
  EXPECT_GT(acted, 50);
}

}  // namespace
