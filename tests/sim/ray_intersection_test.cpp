#include "vsnav/sim/ray_intersection.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/random.hpp"

namespace {

using vsnav::sim::BoxObstacle;
using vsnav::sim::intersect_ray_box;
using vsnav::sim::intersect_ray_circle;
using vsnav::sim::intersect_ray_segment;
using vsnav::testutil::Rng;
using vsnav::testutil::uniform;

TEST(RaySegment, HitsAtTheDistanceAndPositionAlongTheSegment) {
  const auto hit = intersect_ray_segment({0.0, 0.0}, {1.0, 0.0}, {2.0, -1.0}, {2.0, 3.0});
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->t, 2.0, 1e-12);
  EXPECT_NEAR(hit->s, 0.25, 1e-12);
}

TEST(RaySegment, MissesBehindBesideAndParallel) {
  EXPECT_FALSE(intersect_ray_segment({0.0, 0.0}, {-1.0, 0.0}, {2.0, -1.0}, {2.0, 1.0}));
  EXPECT_FALSE(intersect_ray_segment({0.0, 0.0}, {1.0, 0.0}, {2.0, 0.5}, {2.0, 1.0}));
  EXPECT_FALSE(intersect_ray_segment({0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}, {3.0, 1.0}));
}

TEST(RayCircle, EntersAndLeavesAtTheAnalyticDistances) {
  // Offset 0.3 from the centre line of a circle of radius 0.5 at distance 4: chord half-length 0.4.
  const auto interval = intersect_ray_circle({0.0, 0.3}, {1.0, 0.0}, {4.0, 0.0}, 0.5);
  ASSERT_TRUE(interval.has_value());
  EXPECT_NEAR(interval->t_enter, 3.6, 1e-12);
  EXPECT_NEAR(interval->t_exit, 4.4, 1e-12);
  EXPECT_NEAR(interval->enter_normal.x(), -0.8, 1e-12);
  EXPECT_NEAR(interval->enter_normal.y(), 0.6, 1e-12);
  EXPECT_FALSE(intersect_ray_circle({0.0, 0.6}, {1.0, 0.0}, {4.0, 0.0}, 0.5));
  EXPECT_FALSE(intersect_ray_circle({0.0, 0.0}, {-1.0, 0.0}, {4.0, 0.0}, 0.5));
}

TEST(RayBox, AgreesWithItsFourSidesAsSegmentsForRandomRays) {
  Rng rng(11);
  for (int trial = 0; trial < vsnav::testutil::property_cases(2000); ++trial) {
    SCOPED_TRACE(trial);
    BoxObstacle box;
    box.center = vsnav::testutil::random_point(rng, 3.0);
    box.size = {uniform(rng, 0.1, 2.0), uniform(rng, 0.1, 2.0)};
    box.yaw = uniform(rng, -3.1, 3.1);
    const Eigen::Vector2d origin = vsnav::testutil::random_point(rng, 6.0);
    const double angle = uniform(rng, -3.1, 3.1);
    const Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
    const auto corners = box.footprint();
    double nearest = INFINITY;
    for (int k = 0; k < 4; ++k) {
      if (const auto hit = intersect_ray_segment(origin, direction, corners[k], corners[(k + 1) % 4])) {
        nearest = std::min(nearest, hit->t);
      }
    }
    const auto interval = intersect_ray_box(origin, direction, box);
    const bool inside = vsnav::sim::signed_distance_to_obstacle(origin, box) < 0.0;
    if (inside) {
      ASSERT_TRUE(interval.has_value());
      EXPECT_LT(interval->t_enter, 0.0);
      EXPECT_NEAR(interval->t_exit, nearest, 1e-9);
    } else if (std::isfinite(nearest)) {
      ASSERT_TRUE(interval.has_value());
      EXPECT_NEAR(interval->t_enter, nearest, 1e-9);
      // The entry normal is the outward normal of the side hit: it faces the ray.
      EXPECT_LT(interval->enter_normal.dot(direction), 1e-12);
    } else {
      EXPECT_FALSE(interval.has_value() && interval->t_enter >= 0.0);
    }
  }
}

}  // namespace
