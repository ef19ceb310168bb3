#include "vsnav/laser/convex_chain.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "laser/random_scenes.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/polyline.hpp"
#include "vsnav/laser/obstacle_model.hpp"

namespace vsnav::laser {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const Eigen::Vector2d kSensor = Eigen::Vector2d::Zero();

// > 0 when p is on the sensor's side of the line a → b: how far "in front" of the chord it lies [m].
double in_front(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = (b - a).normalized();
  const auto side = [&](const Eigen::Vector2d& q) { return d.x() * (q - a).y() - d.y() * (q - a).x(); };
  return side(kSensor) >= 0.0 ? side(p) : -side(p);
}

std::vector<Eigen::Vector2d> cluster_of(const testutil::Scene& scene) {
  ObstacleModel model;
  model.update(testutil::cast_scan(scene));
  EXPECT_EQ(model.size(), 1U);
  return model.size() == 1 ? std::vector<Eigen::Vector2d>(model.points(0).begin(), model.points(0).end())
                           : std::vector<Eigen::Vector2d>{};
}

TEST(ConvexChain, KeepsTheCornerOfAnLPointingAtTheSensor) {
  // An L whose corner (2, 0) points at the laser: the corner is convex as seen from it.
  const auto points = cluster_of(testutil::Scene().polyline({{3.0, 1.0}, {2.0, 0.0}, {3.0, -1.0}}));
  const auto vertices = convex_chain(points, kSensor);
  ASSERT_EQ(vertices.size(), 3U);
  EXPECT_LT((points[vertices[1]] - Eigen::Vector2d(2.0, 0.0)).norm(), 0.02);
}

TEST(ConvexChain, BridgesAnLCornerPointingAway) {
  // The inside of an L: its corner is concave as seen from the laser, so the chain is the chord.
  const auto points = cluster_of(testutil::Scene().polyline({{2.0, 1.0}, {3.0, 0.0}, {2.0, -1.0}}));
  EXPECT_EQ(convex_chain(points, kSensor).size(), 2U);
}

TEST(ConvexChain, BridgesTheMouthOfAUShape) {
  // A U open towards the laser: the robot must not be drawn into it.
  const auto points = cluster_of(testutil::Scene().polyline({{2.0, 0.6}, {3.0, 0.6}, {3.0, -0.6}, {2.0, -0.6}}));
  const auto vertices = convex_chain(points, kSensor);
  ASSERT_EQ(vertices.size(), 2U);
  for (const Eigen::Vector2d& p : points) {
    EXPECT_LE(in_front(p, points[vertices[0]], points[vertices[1]]), 1e-9);
  }
}

TEST(ConvexChain, KeepsNoVertexConcaveTowardsTheSensorAndNoPointFarInFront) {
  testutil::Rng rng(21);
  ObstacleModel model;
  const double threshold = ConvexChainParams{}.split_threshold;
  for (int c = 0; c < testutil::property_cases(300); ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    model.update(testutil::cast_scan(testutil::Scene().polyline(testutil::random_polygon(rng))));
    for (std::size_t o = 0; o < model.size(); ++o) {
      const auto points = model.points(o);
      const auto vertices = convex_chain(points, kSensor);
      ASSERT_GE(vertices.size(), 2U);
      for (std::size_t j = 0; j + 1 < vertices.size(); ++j) {
        for (std::size_t k = vertices[j]; k <= vertices[j + 1]; ++k) {
          EXPECT_LE(in_front(points[k], points[vertices[j]], points[vertices[j + 1]]), threshold + 1e-12);
        }
      }
      for (std::size_t j = 1; j + 1 < vertices.size(); ++j) {
        // Each inner vertex bulges towards the sensor: it is in front of its neighbours' chord.
        EXPECT_GT(in_front(points[vertices[j]], points[vertices[j - 1]], points[vertices[j + 1]]), 0.0);
      }
    }
  }
}

TEST(ConvexChain, TurnsOneWayOnly) {
  // Convex as seen from the sensor: in beam order (counter-clockwise about the sensor) every turn is to the
  // right, i.e. every triangle of consecutive vertices is clockwise (eq. 2.4's area < 0).
  testutil::Rng rng(22);
  ObstacleModel model;
  for (int c = 0; c < testutil::property_cases(300); ++c) {
    model.update(testutil::cast_scan(testutil::Scene().polyline(testutil::random_polygon(rng))));
    for (std::size_t o = 0; o < model.size(); ++o) {
      const auto chain = model.convex_chain(o);
      for (std::size_t j = 1; j + 1 < chain.size(); ++j) {
        EXPECT_LT(geometry::signed_triangle_area(chain[j - 1], chain[j], chain[j + 1]), 0.0) << "case " << c;
      }
    }
  }
}

TEST(ConvexChain, RejectsANonPositiveThreshold) {
  EXPECT_THAT([] { validate(ConvexChainParams{-1.0}); },
              ThrowsMessage<ConfigError>(HasSubstr("laser.convex_chain.split_threshold")));
}

}  // namespace
}  // namespace vsnav::laser
