#include "vsnav/laser/obstacle_boundary.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "laser/scan_scenes.hpp"
#include "support/random.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/laser/obstacle_model.hpp"

namespace vsnav::laser {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using geometry::pi;

constexpr EnvelopeDistances kEnvelopes{0.45, 0.7};

// The boundary of a wall at x = 2 seen from the origin: beam order runs from y < 0 to y > 0, so the
// boundary's increasing parameter points along +y with the laser on its left.
geometry::CubicBSpline wall_boundary() {
  ObstacleModel model;
  EXPECT_EQ(model.update(testutil::cast_scan(testutil::Scene().polyline({{2.0, -3.0}, {2.0, 3.0}}))), 1U);
  return model.boundary(0);
}

TEST(ObstacleBoundary, DeltaIsTheExactDistancePositiveOutsideWhenGoingClockwise) {
  const auto boundary = wall_boundary();
  testutil::Rng rng(1);
  for (int i = 0; i < 200; ++i) {
    const geometry::Pose2 pose{testutil::uniform(rng, 0.5, 1.9), testutil::uniform(rng, -1.0, 1.0),
                               testutil::uniform(rng, -pi, pi)};
    const double distance = 2.0 - pose.x;
    const auto cw = obstacle_boundary_errors(boundary, pose, Circumnavigation::clockwise, kEnvelopes);
    EXPECT_NEAR(cw.boundary.lateral_distance, distance, 1e-9);
    EXPECT_NEAR(cw.distance, distance, 1e-9);
    EXPECT_NEAR(cw.inner_envelope.lateral_distance, distance - 0.45, 1e-9);
    EXPECT_NEAR(cw.outer_envelope.lateral_distance, distance - 0.7, 1e-9);
    EXPECT_NEAR(cw.boundary.heading_error, geometry::angle_difference(pose.theta, pi / 2.0), 1e-9);  // path along +y
    EXPECT_FALSE(cw.on_end_cap);
    const auto ccw = obstacle_boundary_errors(boundary, pose, Circumnavigation::counter_clockwise, kEnvelopes);
    EXPECT_NEAR(ccw.boundary.lateral_distance, -distance, 1e-9);
    EXPECT_NEAR(ccw.inner_envelope.lateral_distance, -(distance - 0.45), 1e-9);
    EXPECT_NEAR(ccw.boundary.heading_error, geometry::angle_difference(pose.theta, -pi / 2.0), 1e-9);
  }
}

TEST(ObstacleBoundary, DeltaChangesAtSpeedTimesSinAlpha) {
  // The kinematics the path-following law of THESIS §5 assumes: δ̇ = υ sin α. This pins the signs of δ and α
  // together, for both senses, on a curved boundary.
  ObstacleModel model;
  ASSERT_EQ(model.update(testutil::cast_scan(testutil::Scene().circle({2.0, 0.0}, 0.5))), 1U);
  const auto& boundary = model.boundary(0);
  testutil::Rng rng(2);
  const double step = 1e-6;  // [m] of forward motion
  for (const auto direction : {Circumnavigation::clockwise, Circumnavigation::counter_clockwise}) {
    for (int i = 0; i < 100; ++i) {
      const geometry::Pose2 pose{testutil::uniform(rng, 0.6, 1.2), testutil::uniform(rng, -0.3, 0.3),
                                 testutil::uniform(rng, -pi, pi)};
      const geometry::Pose2 moved{pose.x + step * std::cos(pose.theta), pose.y + step * std::sin(pose.theta), pose.theta};
      const auto now = obstacle_boundary_errors(boundary, pose, direction, kEnvelopes);
      const auto next = obstacle_boundary_errors(boundary, moved, direction, kEnvelopes);
      if (now.on_end_cap || next.on_end_cap) {
        continue;
      }
      EXPECT_NEAR((next.boundary.lateral_distance - now.boundary.lateral_distance) / step,
                  std::sin(now.boundary.heading_error), 1e-4);
      EXPECT_NEAR((next.inner_envelope.lateral_distance - now.inner_envelope.lateral_distance) / step,
                  std::sin(now.inner_envelope.heading_error), 1e-4);
    }
  }
}

TEST(ObstacleBoundary, HeadingErrorChangesAsThePathCurvatureSays) {
  // The rest of the path-following kinematics: driving straight (ω = 0), α̇ = −χ υ cos α / (1 − χ δ). With
  // δ̇ = υ sin α this pins χ's sign against δ's and α's, and the envelope curvature χ/(1 − sχd) against the
  // offset's geometry, on the envelopes' round caps too.
  ObstacleModel model;
  ASSERT_EQ(model.update(testutil::cast_scan(testutil::Scene().circle({2.0, 0.0}, 0.5))), 1U);
  const auto& boundary = model.boundary(0);
  testutil::Rng rng(3);
  const double step = 1e-6;  // [m] of forward motion
  const auto predicted_rate = [](const geometry::PathError& e) {
    return -e.curvature * std::cos(e.heading_error) / (1.0 - e.curvature * e.lateral_distance);
  };
  int on_caps = 0;
  for (const auto direction : {Circumnavigation::clockwise, Circumnavigation::counter_clockwise}) {
    for (int i = 0; i < 200; ++i) {
      const geometry::Pose2 pose{testutil::uniform(rng, 0.5, 2.0), testutil::uniform(rng, -1.5, 1.5),
                                 testutil::uniform(rng, -pi, pi)};
      const geometry::Pose2 moved{pose.x + step * std::cos(pose.theta), pose.y + step * std::sin(pose.theta), pose.theta};
      const auto now = obstacle_boundary_errors(boundary, pose, direction, kEnvelopes);
      const auto next = obstacle_boundary_errors(boundary, moved, direction, kEnvelopes);
      if (now.on_end_cap != next.on_end_cap || now.distance < 0.05) {
        continue;  // across the joint, or so close that the foot jumps
      }
      const auto rate = [&](const geometry::PathError& a, const geometry::PathError& b) {
        return geometry::angle_difference(b.heading_error, a.heading_error) / step;
      };
      if (!now.on_end_cap) {
        EXPECT_NEAR(rate(now.boundary, next.boundary), predicted_rate(now.boundary), 1e-3);
      }
      EXPECT_NEAR(rate(now.inner_envelope, next.inner_envelope), predicted_rate(now.inner_envelope), 1e-3);
      EXPECT_NEAR(rate(now.outer_envelope, next.outer_envelope), predicted_rate(now.outer_envelope), 1e-3);
      on_caps += now.on_end_cap ? 1 : 0;
    }
  }
  EXPECT_GT(on_caps, 20);  // the caps were exercised
}

TEST(ObstacleBoundary, GoingRoundACylinderCounterClockwiseTurnsLeftWithTheEnvelopeRadius) {
  const Eigen::Vector2d centre(2.0, 0.0);
  const double radius = 0.5;
  ObstacleModel model;
  ASSERT_EQ(model.update(testutil::cast_scan(testutil::Scene().circle(centre, radius))), 1U);
  const geometry::Pose2 pose{1.0, 0.0, pi / 2.0};  // 0.5 m from the cylinder, facing +y
  const auto ccw = obstacle_boundary_errors(model.boundary(0), pose, Circumnavigation::counter_clockwise, kEnvelopes);
  // The spline through the convex chain approximates the circle: curvature within 15 % of 1/r.
  EXPECT_NEAR(ccw.boundary.curvature, 1.0 / radius, 0.15 / radius);
  // χ₀ = 1/(r_obs + d₀), THESIS §5, from the boundary's own curvature.
  const double r_obs = 1.0 / ccw.boundary.curvature;
  EXPECT_NEAR(ccw.inner_envelope.curvature, 1.0 / (r_obs + 0.45), 1e-12);
  EXPECT_NEAR(ccw.outer_envelope.curvature, 1.0 / (r_obs + 0.7), 1e-12);
  EXPECT_LT(ccw.boundary.lateral_distance, 0.0);  // the robot is right of a counter-clockwise path
  const auto cw = obstacle_boundary_errors(model.boundary(0), pose, Circumnavigation::clockwise, kEnvelopes);
  EXPECT_NEAR(cw.boundary.curvature, -ccw.boundary.curvature, 1e-12);
  EXPECT_NEAR(cw.inner_envelope.curvature, -ccw.inner_envelope.curvature, 1e-12);
  EXPECT_NEAR(cw.boundary.lateral_distance, -ccw.boundary.lateral_distance, 1e-12);
}

TEST(ObstacleBoundary, BeyondAnEndTheEnvelopeIsARoundCap) {
  const auto boundary = wall_boundary();  // ends at the last beams that hit it, near (2, ±3)
  const Eigen::Vector2d end = boundary.point(boundary.max_parameter());
  const geometry::Pose2 pose{end.x(), end.y() + 0.6, 0.0};  // 0.6 m past the end, facing +x
  const auto cw = obstacle_boundary_errors(boundary, pose, Circumnavigation::clockwise, kEnvelopes);
  ASSERT_TRUE(cw.on_end_cap);
  EXPECT_NEAR(cw.distance, 0.6, 1e-9);
  EXPECT_NEAR(cw.inner_envelope.lateral_distance, 0.6 - 0.45, 1e-9);
  EXPECT_NEAR(cw.inner_envelope.curvature, -1.0 / 0.45, 1e-12);  // clockwise round the end point
  EXPECT_NEAR(cw.boundary.heading_error, 0.0, 1e-9);  // the cap's tangent past the +y end points along +x
  const auto ccw = obstacle_boundary_errors(boundary, pose, Circumnavigation::counter_clockwise, kEnvelopes);
  EXPECT_NEAR(ccw.inner_envelope.lateral_distance, -(0.6 - 0.45), 1e-9);
  EXPECT_NEAR(ccw.inner_envelope.curvature, 1.0 / 0.45, 1e-12);
  EXPECT_NEAR(std::abs(ccw.boundary.heading_error), pi, 1e-9);
}

TEST(ObstacleBoundary, TheCapJoinsTheOffsetCurveWithoutAJumpInDelta) {
  const auto boundary = wall_boundary();
  const Eigen::Vector2d end = boundary.point(boundary.max_parameter());
  const auto at = [&](double dy) {
    return obstacle_boundary_errors(boundary, {end.x() - 0.5, end.y() + dy, 0.3}, Circumnavigation::clockwise, kEnvelopes);
  };
  EXPECT_NEAR(at(-1e-7).inner_envelope.lateral_distance, at(1e-7).inner_envelope.lateral_distance, 1e-6);
  EXPECT_NEAR(at(-1e-7).inner_envelope.heading_error, at(1e-7).inner_envelope.heading_error, 1e-5);
}

TEST(ObstacleBoundary, HeadingChoosesTheSenseTheRobotAlreadyGoes) {
  const auto boundary = wall_boundary();
  EXPECT_EQ(heading_circumnavigation(boundary, {1.0, 0.0, 1.0}), Circumnavigation::clockwise);
  EXPECT_EQ(heading_circumnavigation(boundary, {1.0, 0.0, -1.0}), Circumnavigation::counter_clockwise);
}

TEST(ObstacleBoundary, EnvelopePolylineStaysAtItsDistanceOnTheSensorSide) {
  const auto boundary = wall_boundary();
  const auto envelope = envelope_polyline(boundary, 0.45);
  for (const Eigen::Vector2d& p : envelope) {
    EXPECT_NEAR(std::abs(boundary.project(p).signed_distance), 0.45, 1e-6);
  }
  EXPECT_NEAR(envelope.front().x(), 2.0 + 0.45, 1e-9);  // the caps reach round behind the wall's ends
  EXPECT_NEAR(envelope.back().x(), 2.0 + 0.45, 1e-9);
  EXPECT_NEAR(envelope[envelope.size() / 2].x(), 2.0 - 0.45, 1e-9);
}

TEST(ObstacleBoundary, RejectsEnvelopesInTheWrongOrder) {
  const auto boundary = wall_boundary();
  EXPECT_THAT([&] { obstacle_boundary_errors(boundary, {}, Circumnavigation::clockwise, {0.7, 0.45}); },
              ThrowsMessage<ConfigError>(HasSubstr("laser.envelopes.outer")));
}

}  // namespace
}  // namespace vsnav::laser
