#include "vsnav/laser/obstacle_model.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "laser/random_scenes.hpp"
#include "support/allocation_counter.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::laser {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::size_t obstacles_in(const testutil::Scene& scene) {
  ObstacleModel model;
  return model.update(testutil::cast_scan(scene));
}

TEST(ObstacleModel, AWallIsOneObstacleWithAStraightBoundary) {
  ObstacleModel model;
  ASSERT_EQ(model.update(testutil::cast_scan(testutil::Scene().polyline({{1.5, -3.0}, {1.5, 3.0}}))), 1U);
  EXPECT_EQ(model.chain(0).size(), 2U);
  EXPECT_EQ(model.convex_chain(0).size(), 2U);
  for (double u = 0.0; u <= model.boundary(0).max_parameter(); u += 0.1) {
    EXPECT_NEAR(model.boundary(0).point(u).x(), 1.5, 1e-9);
  }
}

TEST(ObstacleModel, ABoxIsOneObstacleAtEveryPose) {
  for (const double yaw : {0.0, 0.3, geometry::pi / 4.0, 1.2}) {
    for (const double bearing : {-1.0, 0.0, 0.7}) {
      SCOPED_TRACE("yaw " + std::to_string(yaw) + " bearing " + std::to_string(bearing));
      const Eigen::Vector2d centre = 2.0 * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
      ObstacleModel model;
      ASSERT_EQ(model.update(testutil::cast_scan(testutil::Scene().box(centre, 0.6, 0.4, yaw))), 1U);
      // One or two faces are visible: a chain of one or two segments, convex as seen from the laser.
      EXPECT_GE(model.chain(0).size(), 2U);
      EXPECT_LE(model.chain(0).size(), 3U);
      EXPECT_LE(model.convex_chain(0).size(), 3U);
    }
  }
}

TEST(ObstacleModel, TheBoundaryPassesThroughEveryConvexChainVertex) {
  ObstacleModel model;
  ASSERT_EQ(model.update(testutil::cast_scan(testutil::Scene().box({2.0, 0.3}, 0.6, 0.4, 0.5))), 1U);
  const auto chain = model.convex_chain(0);
  for (std::size_t k = 0; k < chain.size(); ++k) {
    EXPECT_LT((model.boundary(0).point(static_cast<double>(k)) - chain[k]).norm(), 1e-12);
  }
}

TEST(ObstacleModel, ACylinderGivesABoundaryOnItsCircle) {
  const Eigen::Vector2d centre(2.0, 0.5);
  const double radius = 0.3;
  ObstacleModel model;
  ASSERT_EQ(model.update(testutil::cast_scan(testutil::Scene().circle(centre, radius))), 1U);
  EXPECT_GE(model.convex_chain(0).size(), 3U);  // an arc of ≈ 150° needs several vertices at 5 cm
  const auto& boundary = model.boundary(0);
  for (double u = 0.0; u <= boundary.max_parameter(); u += 0.05) {
    // Chords of the arc within thr_p of it; the spline between the vertices stays as close.
    EXPECT_NEAR((boundary.point(u) - centre).norm(), radius, 0.05);
  }
}

TEST(ObstacleModel, AnLCornerIsOneObstacle) {
  EXPECT_EQ(obstacles_in(testutil::Scene().polyline({{3.0, 1.0}, {2.0, 0.0}, {3.0, -1.0}})), 1U);
  EXPECT_EQ(obstacles_in(testutil::Scene().polyline({{2.0, 1.0}, {3.0, 0.0}, {2.0, -1.0}})), 1U);
}

TEST(ObstacleModel, AUShapeIsOneObstacleBridgedAcrossItsMouth) {
  ObstacleModel model;
  ASSERT_EQ(model.update(testutil::cast_scan(
                testutil::Scene().polyline({{2.0, 0.6}, {3.0, 0.6}, {3.0, -0.6}, {2.0, -0.6}}))),
            1U);
  EXPECT_EQ(model.chain(0).size(), 4U);  // the polygonal chain keeps the U
  EXPECT_EQ(model.convex_chain(0).size(), 2U);
}

TEST(ObstacleModel, TwoBoxesCloserThanTheMergeThresholdAreOneObstacle) {
  testutil::Scene near;
  near.box({2.0, 0.325}, 0.4, 0.5, 0.0).box({2.0, -0.325}, 0.4, 0.5, 0.0);
  EXPECT_EQ(obstacles_in(near), 1U);
  testutil::Scene apart;
  apart.box({2.0, 0.6}, 0.4, 0.5, 0.0).box({2.0, -0.6}, 0.4, 0.5, 0.0);
  EXPECT_EQ(obstacles_in(apart), 2U);
}

TEST(ObstacleModel, SaltPepperAndNanReturnsDoNotChangeTheObstacles) {
  testutil::Scene scene;
  scene.box({2.0, 1.0}, 0.5, 0.5, 0.3).box({2.5, -0.8}, 0.6, 0.3, -0.4).circle({1.2, 0.0}, 0.15);
  const LaserScan clean = testutil::cast_scan(scene);
  ObstacleModel reference;
  ASSERT_EQ(reference.update(clean), 3U);
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 rng(seed);
    LaserScan noisy = clean;
    testutil::add_salt_pepper_and_nan(noisy, 0.05, rng);
    ObstacleModel model;
    ASSERT_EQ(model.update(noisy), 3U) << "seed " << seed;
    for (std::size_t o = 0; o < 3; ++o) {
      // The same object: nearly all its points are true returns of that object (a few salt returns that
      // happen to land next to each other and to the object cannot be told from it in one scan).
      std::size_t true_returns = 0;
      for (const Eigen::Vector2d& p : model.points(o)) {
        const auto on_reference = [&](const Eigen::Vector2d& q) { return (p - q).norm() < 1e-12; };
        const auto reference_points = reference.points(o);
        true_returns += std::any_of(reference_points.begin(), reference_points.end(), on_reference) ? 1 : 0;
      }
      EXPECT_GE(static_cast<double>(true_returns), 0.9 * static_cast<double>(model.points(o).size())) << "seed " << seed;
      // and it keeps most of them: 10 % of the beams are replaced, and a short run may lose its end.
      EXPECT_GE(static_cast<double>(true_returns), 0.7 * static_cast<double>(reference.points(o).size())) << "seed " << seed;
    }
  }
}

TEST(ObstacleModel, ABoxBehindAFullTurnScannerIsOneConvexObstacle) {
  LaserScan header = testutil::urg04lx_scan_header(1440);
  header.angle_min = -geometry::pi;
  header.angle_increment = 2.0 * geometry::pi / 1440.0;
  ObstacleModel model;
  ASSERT_EQ(model.update(testutil::cast_scan(testutil::Scene().box({-2.0, 0.1}, 0.4, 0.8, 0.3), header)), 1U);
  EXPECT_LE(model.convex_chain(0).size(), 3U);  // one or two faces, across the seam
  EXPECT_LT(std::abs(model.boundary(0).project({0.0, 0.0}).signed_distance - 1.75), 0.15);
}

TEST(ObstacleModel, AScanWithNoValidReturnHasNoObstacle) {
  LaserScan scan = testutil::urg04lx_scan_header();
  scan.ranges.assign(scan.ranges.size(), std::numeric_limits<double>::quiet_NaN());
  ObstacleModel model;
  EXPECT_EQ(model.update(scan), 0U);
  EXPECT_TRUE(model.empty());
}

// Found by the navigator harness: beams that share an angle (an increment of 1e-12 rad) put every return of a
// cluster on one spot, through which no spline passes; update threw half way and left a model whose steps
// disagreed (its next reader went past the control points' groups).
TEST(ObstacleModel, ReturnsThatAllFallOnOneSpotAreAPointObstacleOneMillimetreAcross) {
  LaserScan scan = testutil::urg04lx_scan_header();
  scan.angle_min = 0.3;
  scan.angle_increment = 1e-12;
  scan.ranges.assign(40, 2.0);
  ObstacleModel model;
  ASSERT_EQ(model.update(scan), 1U);
  const Eigen::Vector2d spot = 2.0 * Eigen::Vector2d(std::cos(0.3), std::sin(0.3));
  EXPECT_NEAR(model.boundary(0).length(), 1e-3, 1e-9);
  for (const Eigen::Vector2d& b : model.spline_control_points(0)) {
    EXPECT_LT((b - spot).norm(), 0.6e-3);
    // Across the line of sight from the laser.
    EXPECT_NEAR((b - spot).dot(spot.normalized()), 0.0, 1e-12);
  }
  EXPECT_EQ(model.points(0).size(), 40U);  // the returns themselves stay for the collision prediction
}

TEST(ObstacleModel, AnEmptyScanIsAnInputError) {
  LaserScan scan = testutil::urg04lx_scan_header();
  scan.ranges.clear();
  ObstacleModel model;
  EXPECT_THAT([&] { model.update(scan); }, ThrowsMessage<InputError>(HasSubstr("ranges is empty")));
}

TEST(ObstacleModel, WorksInTheRobotFrameOfAMountedLaser) {
  const geometry::Pose2 robot_T_laser{0.25, 0.1, 0.2};
  ObstacleModel model({}, robot_T_laser);
  // A wall at x = 2 in the laser frame is at robot_T_laser · (2, y) in the robot frame.
  ASSERT_EQ(model.update(testutil::cast_scan(testutil::Scene().polyline({{2.0, -3.0}, {2.0, 3.0}}))), 1U);
  const geometry::Pose2 laser_T_robot = robot_T_laser.inverse();
  for (const Eigen::Vector2d& p : model.points(0)) {
    EXPECT_NEAR(laser_T_robot.transform(p).x(), 2.0, 1e-9);
  }
  EXPECT_EQ(model.viewpoint(), Eigen::Vector2d(0.25, 0.1));
}

TEST(ObstacleModel, ControlPointsAreTheDeBoorPointsOfTheBoundary) {
  ObstacleModel model;
  ASSERT_EQ(model.update(testutil::cast_scan(testutil::Scene().circle({2.0, 0.0}, 0.4))), 1U);
  const auto S = model.convex_chain(0);
  const auto B = model.spline_control_points(0);
  ASSERT_EQ(B.size(), S.size());
  EXPECT_LT((B.front() - S.front()).norm(), 1e-12);
  EXPECT_LT((B.back() - S.back()).norm(), 1e-12);
  for (std::size_t i = 1; i + 1 < S.size(); ++i) {
    EXPECT_LT(((B[i - 1] + 4.0 * B[i] + B[i + 1]) / 6.0 - S[i]).norm(), 1e-12);  // eq. 2.5
  }
}

TEST(ObstacleModel, UpdateAllocatesNothingAfterWarmUp) {
  testutil::Rng rng(3);
  std::vector<LaserScan> scans;
  for (int i = 0; i < 20; ++i) {
    testutil::Scene scene;
    scene.polyline(testutil::random_polygon(rng)).polyline(testutil::random_polygon(rng)).box({3.0, -1.5}, 0.5, 0.5, 0.1);
    scans.push_back(testutil::cast_scan(scene));
  }
  ObstacleModel model;
  for (const LaserScan& scan : scans) {
    model.update(scan);  // warm-up: the buffers grow to the largest scene
  }
  const long before = testutil::allocation_count();
  for (const LaserScan& scan : scans) {
    model.update(scan);
  }
  EXPECT_EQ(testutil::allocation_count() - before, 0);
}

TEST(ObstacleModel, RejectsParametersOutOfRange) {
  ObstacleModelParams params;
  params.merge.large_gap_distance = 0.0;
  EXPECT_THAT([&] { ObstacleModel model(params); },
              ThrowsMessage<ConfigError>(HasSubstr("laser.merge.large_gap_distance")));
}

TEST(SetParameter, SetsEachKeyWithOrWithoutTheLaserPrefix) {
  ObstacleModelParams params;
  set_parameter(params, "laser.filter.isolated_point_threshold", "0.15");
  set_parameter(params, "segmentation.min_points", "5");
  set_parameter(params, "merge.small_gap_max_angle", "0.1");
  set_parameter(params, "polygonal_chain.least_squares_refinement", "true");
  set_parameter(params, "spline_method", "tangents");
  EXPECT_DOUBLE_EQ(params.filter.isolated_point_threshold, 0.15);
  EXPECT_EQ(params.segmentation.min_points, 5U);
  EXPECT_DOUBLE_EQ(params.merge.small_gap_max_angle, 0.1);
  EXPECT_TRUE(params.polygonal_chain.least_squares_refinement);
  EXPECT_EQ(params.spline_method, geometry::SplineMethod::tangents);
}

TEST(SetParameter, RejectsUnknownKeysBadTextAndValuesOutOfRangeLeavingTheParamsAlone) {
  ObstacleModelParams params;
  EXPECT_THAT([&] { set_parameter(params, "merge.gap", "1"); },
              ThrowsMessage<ConfigError>(AllOf(HasSubstr("laser.merge.gap"), HasSubstr("known keys: merge.small_gap_max_angle"))));
  EXPECT_THAT([&] { set_parameter(params, "merge.small_gap_distance", "far"); },
              ThrowsMessage<ConfigError>(HasSubstr("'far' is not a number")));
  EXPECT_THAT([&] { set_parameter(params, "convex_chain.split_threshold", "-0.1"); },
              ThrowsMessage<ConfigError>(HasSubstr("laser.convex_chain.split_threshold")));
  EXPECT_THAT([&] { set_parameter(params, "segmentation.min_points", "2.5"); },
              ThrowsMessage<ConfigError>(HasSubstr("whole number")));
  EXPECT_DOUBLE_EQ(params.convex_chain.split_threshold, ConvexChainParams{}.split_threshold);
}

}  // namespace
}  // namespace vsnav::laser
