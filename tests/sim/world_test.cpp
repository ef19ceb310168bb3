// The world's floor geometry: the distance from a segment to an obstacle's footprint, which the random scenario
// generator and the shortest free path both use.

#include "vsnav/sim/world.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "support/random.hpp"

namespace {

using vsnav::sim::BoxObstacle;
using vsnav::sim::CylinderObstacle;
using vsnav::sim::Obstacle;
using vsnav::sim::segment_crosses_obstacle;
using vsnav::sim::segment_obstacle_distance;
using vsnav::sim::signed_distance_to_obstacle;
using vsnav::testutil::random_point;
using vsnav::testutil::Rng;
using vsnav::testutil::uniform;

Obstacle random_obstacle(Rng& rng) {
  if (uniform(rng, 0.0, 1.0) < 0.5) {
    CylinderObstacle cylinder;
    cylinder.center = random_point(rng, 1.0);
    cylinder.radius = uniform(rng, 0.05, 0.8);
    return cylinder;
  }
  BoxObstacle box;
  box.center = random_point(rng, 1.0);
  box.size = {uniform(rng, 0.05, 1.5), uniform(rng, 0.05, 1.5)};
  box.yaw = uniform(rng, -3.2, 3.2);
  return box;
}

TEST(SegmentObstacleDistance, IsTheSmallestDistanceOfTheSegmentsPointsToTheFootprint) {
  Rng rng(5);
  constexpr int kSamples = 2000;
  for (int trial = 0; trial < vsnav::testutil::property_cases(); ++trial) {
    SCOPED_TRACE(trial);
    const Obstacle obstacle = random_obstacle(rng);
    const Eigen::Vector2d a = random_point(rng, 3.0);
    const Eigen::Vector2d b = random_point(rng, 3.0);
    double sampled = signed_distance_to_obstacle(a, obstacle);
    for (int k = 1; k <= kSamples; ++k) {
      sampled = std::min(sampled, signed_distance_to_obstacle(a + (b - a) * k / kSamples, obstacle));
    }
    sampled = std::max(0.0, sampled);
    const double distance = segment_obstacle_distance(a, b, obstacle);
    // The distance is 1-Lipschitz along the segment: the samples' minimum is above the true one by at most half
    // a sample step.
    EXPECT_LE(distance, sampled + 1e-9);
    EXPECT_GE(distance, sampled - 0.5 * (b - a).norm() / kSamples - 1e-9);
    if (segment_crosses_obstacle(a, b, obstacle)) {
      EXPECT_EQ(distance, 0.0);
    }
  }
}

TEST(SegmentObstacleDistance, OfASegmentPassingABoxIsTheGapToItsNearestSide) {
  BoxObstacle box;  // 1 m × 0.5 m, centred at the origin
  box.size = {1.0, 0.5};
  EXPECT_NEAR(segment_obstacle_distance({-2.0, 0.75}, {2.0, 0.75}, box), 0.5, 1e-12);
  EXPECT_NEAR(segment_obstacle_distance({1.2, -3.0}, {1.2, 3.0}, box), 0.7, 1e-12);
  EXPECT_EQ(segment_obstacle_distance({-2.0, 0.0}, {2.0, 0.0}, box), 0.0);  // through it
}

}  // namespace
