#include "vsnav/control/obstacle_envelope.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "support/random.hpp"
#include "vsnav/control/path_following.hpp"
#include "vsnav/control/unicycle.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::control {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using geometry::PathError;
using geometry::Pose2;

// The boundary error for a circle of radius r at the origin, parametrized counter-clockwise: the robot
// outside is right of that direction (δ < 0) and the circle turns left (χ = 1/r).
PathError circle_error(const Pose2& pose, double radius) {
  const double distance = std::hypot(pose.x, pose.y);
  const double tangent = std::atan2(pose.y, pose.x) + geometry::pi / 2.0;
  return {-(distance - radius), geometry::angle_difference(pose.theta, tangent), 1.0 / radius};
}

TEST(ObstacleEnvelope, ReversingTwiceGivesTheSameError) {
  const PathError e{0.3, 2.5, -0.7};
  const PathError back = reversed(reversed(e));
  EXPECT_DOUBLE_EQ(back.lateral_distance, e.lateral_distance);
  EXPECT_NEAR(back.heading_error, e.heading_error, 1e-15);
  EXPECT_DOUBLE_EQ(back.curvature, e.curvature);
}

TEST(ObstacleEnvelope, ClockwiseKeepsTheBoundaryOnTheRight) {
  const PathError e{-0.8, 0.1, 0.5};  // robot right of the parameter direction
  EXPECT_GT(boundary_error_along(e, Circumnavigation::clockwise).lateral_distance, 0.0);
  EXPECT_LT(boundary_error_along(e, Circumnavigation::counter_clockwise).lateral_distance, 0.0);
  EXPECT_DOUBLE_EQ(boundary_error_along(e, Circumnavigation::counter_clockwise).curvature, 0.5);
}

TEST(ObstacleEnvelope, EnvelopeOfACircleIsTheConcentricCircleAtD0) {
  const double r = 1.0;
  const double d0 = 0.6;
  const Pose2 robot{0.0, -2.0, 0.0};  // 1 m from the circle, 0.4 m outside ξ₀
  const PathError ccw = envelope_error(boundary_error_along(circle_error(robot, r), Circumnavigation::counter_clockwise),
                                       Circumnavigation::counter_clockwise, d0);
  EXPECT_NEAR(ccw.lateral_distance, -0.4, 1e-12);  // right of ξ₀ run counter-clockwise
  EXPECT_NEAR(ccw.curvature, 1.0 / (r + d0), 1e-12);
  EXPECT_NEAR(ccw.heading_error, 0.0, 1e-12);
  const PathError cw = envelope_error(boundary_error_along(circle_error(robot, r), Circumnavigation::clockwise),
                                      Circumnavigation::clockwise, d0);
  EXPECT_NEAR(cw.lateral_distance, 0.4, 1e-12);
  EXPECT_NEAR(cw.curvature, -1.0 / (r + d0), 1e-12);  // eq. 2.10c: radius r_obs + d0, turning right
  EXPECT_NEAR(std::abs(cw.heading_error), geometry::pi, 1e-12);
}

TEST(ObstacleEnvelope, FollowingTheEnvelopeCirclesAtD0InTheChosenDirection) {
  testutil::Rng rng(4);
  const double r = 1.0;
  const double d0 = 0.6;
  for (int i = 0; i < testutil::property_cases(40); ++i) {
    SCOPED_TRACE(i);
    const Circumnavigation direction = i % 2 == 0 ? Circumnavigation::clockwise : Circumnavigation::counter_clockwise;
    const double bearing = testutil::uniform(rng, -geometry::pi, geometry::pi);
    const double distance = testutil::uniform(rng, 1.3, 2.2);
    const double tangent = bearing + (direction == Circumnavigation::clockwise ? -1.0 : 1.0) * geometry::pi / 2.0;
    Pose2 pose{distance * std::cos(bearing), distance * std::sin(bearing), tangent + testutil::uniform(rng, -0.6, 0.6)};
    double swept = 0.0;
    for (int step = 0; step < 1500; ++step) {
      const PathError e = envelope_error(boundary_error_along(circle_error(pose, r), direction), direction, d0);
      const double before = std::atan2(pose.y, pose.x);
      pose = integrate_unicycle(pose, {0.2, path_following_omega(0.2, e, {2.0})}, 0.1);
      swept += geometry::angle_difference(std::atan2(pose.y, pose.x), before);
    }
    EXPECT_NEAR(std::hypot(pose.x, pose.y), r + d0, 0.01);
    // Clockwise sweeps negative angles about the obstacle.
    EXPECT_EQ(swept < 0.0, direction == Circumnavigation::clockwise);
  }
}

TEST(ObstacleEnvelope, ChoosesTheWayRoundThatMakesProgressTowardsTheGoal) {
  // Boundary running +x, robot below it (right of it, δ < 0), goal towards +x: travelling +x keeps the
  // obstacle on the left → counter-clockwise.
  EXPECT_EQ(choose_circumnavigation(0.0, -0.8, {1.0, 0.2}, geometry::pi / 2.0), Circumnavigation::counter_clockwise);
  EXPECT_EQ(choose_circumnavigation(0.0, -0.8, {-1.0, 0.2}, geometry::pi / 2.0), Circumnavigation::clockwise);
  // Goal straight across the boundary (within 10°): the robot's own heading decides, then the tie rule.
  EXPECT_EQ(choose_circumnavigation(0.05, -0.8, {0.0, 1.0}, 1.0), Circumnavigation::counter_clockwise);
  EXPECT_EQ(choose_circumnavigation(0.05, -0.8, {0.0, 1.0}, 2.2), Circumnavigation::clockwise);
  EXPECT_EQ(choose_circumnavigation(0.05, -0.8, {0.0, 1.0}, 1.6, Circumnavigation::clockwise),
            Circumnavigation::clockwise);
  EXPECT_EQ(choose_circumnavigation(0.05, -0.8, {0.0, 1.0}, 1.6), Circumnavigation::counter_clockwise);
}

TEST(ObstacleEnvelope, EnvelopesMustBeOrderedAndPositive) {
  EXPECT_THAT([] { validate(AvoidanceEnvelopes{0.6, 0.6}); },
              ThrowsMessage<ConfigError>(HasSubstr("avoidance.d_plus: must be > d0 = 0.6 m")));
  EXPECT_THAT([] { validate(AvoidanceEnvelopes{0.0, 1.0}); },
              ThrowsMessage<ConfigError>(HasSubstr("avoidance.d0: must be > 0")));
}

}  // namespace
}  // namespace vsnav::control
