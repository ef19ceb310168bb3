#include "vsnav/laser/polygonal_chain.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "laser/random_scenes.hpp"
#include "vsnav/error.hpp"
#include "vsnav/laser/obstacle_model.hpp"

namespace vsnav::laser {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

double line_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = (b - a).normalized();
  const Eigen::Vector2d o = p - a;
  return std::abs(d.x() * o.y() - d.y() * o.x());
}

// Points every 2 cm along the polyline through `corners`.
std::vector<Eigen::Vector2d> sampled(const std::vector<Eigen::Vector2d>& corners) {
  std::vector<Eigen::Vector2d> points;
  for (std::size_t i = 0; i + 1 < corners.size(); ++i) {
    const auto steps = static_cast<int>(std::ceil((corners[i + 1] - corners[i]).norm() / 0.02));
    for (int k = 0; k < steps; ++k) {
      points.push_back(corners[i] + (corners[i + 1] - corners[i]) * (static_cast<double>(k) / steps));
    }
  }
  points.push_back(corners.back());
  return points;
}

TEST(SplitAndMerge, FindsTheCornersOfAnLShape) {
  const auto points = sampled({{0.0, 0.0}, {1.0, 0.0}, {1.0, 0.8}});
  std::vector<std::size_t> vertices;
  split_and_merge(points, 0.05, vertices);
  ASSERT_EQ(vertices.size(), 3U);
  EXPECT_EQ(vertices.front(), 0U);
  EXPECT_NEAR((points[vertices[1]] - Eigen::Vector2d(1.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_EQ(vertices.back(), points.size() - 1);
}

TEST(SplitAndMerge, AStraightRunIsOneSegment) {
  const auto points = sampled({{0.0, 0.0}, {2.0, 1.0}});
  EXPECT_THAT(polygonal_chain(points).vertex_indices, ElementsAre(0U, points.size() - 1));
}

TEST(SplitAndMerge, HandlesOneAndZeroPoints) {
  const std::vector<Eigen::Vector2d> one{{1.0, 2.0}};
  EXPECT_THAT(polygonal_chain(one).vertex_indices, ElementsAre(0U));
  EXPECT_TRUE(polygonal_chain({}).vertex_indices.empty());
}

TEST(SplitAndMerge, EveryPointIsWithinTheThresholdOfItsChainSegment) {
  testutil::Rng rng(11);
  ObstacleModel model;
  for (int c = 0; c < testutil::property_cases(200); ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    model.update(testutil::cast_scan(testutil::Scene().polyline(testutil::random_polygon(rng))));
    for (std::size_t o = 0; o < model.size(); ++o) {
      const auto points = model.points(o);
      const PolygonalChain chain = polygonal_chain(points);
      ASSERT_GE(chain.vertex_indices.size(), 2U);
      for (std::size_t j = 0; j + 1 < chain.vertex_indices.size(); ++j) {
        const std::size_t from = chain.vertex_indices[j];
        const std::size_t to = chain.vertex_indices[j + 1];
        ASSERT_LT(from, to);
        for (std::size_t k = from; k <= to; ++k) {
          EXPECT_LE(line_distance(points[k], points[from], points[to]), 0.05 + 1e-12);
        }
      }
    }
  }
}

TEST(LeastSquaresRefinement, PutsANoisyCornerCloserToTheTrueOne) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.01);
  double raw_error = 0.0;
  double refined_error = 0.0;
  int corners = 0;
  for (int trial = 0; trial < 50; ++trial) {
    auto points = sampled({{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}});
    for (Eigen::Vector2d& p : points) {
      // Drawn in sequence: the order in which a call's arguments are evaluated is the compiler's.
      const double dx = noise(rng);
      const double dy = noise(rng);
      p += Eigen::Vector2d(dx, dy);
    }
    const PolygonalChain raw = polygonal_chain(points, {0.05, false});
    const PolygonalChain refined = polygonal_chain(points, {0.05, true});
    ASSERT_EQ(refined.vertices.size(), raw.vertices.size());
    if (raw.vertices.size() != 3U) {
      // A sample 5σ off its side (the threshold is 0.05 m) rightly splits the side: no single corner to compare.
      continue;
    }
    ++corners;
    raw_error += (raw.vertices[1] - Eigen::Vector2d(1.0, 0.0)).norm();
    refined_error += (refined.vertices[1] - Eigen::Vector2d(1.0, 0.0)).norm();
  }
  EXPECT_GE(corners, 45);
  // The raw corner is a noisy sample (≈ 14 mm off on average); lines fitted to 50 points each meet within a
  // few millimetres of the truth.
  EXPECT_LT(refined_error, 0.5 * raw_error);
  EXPECT_LT(refined_error / corners, 0.006);
}

TEST(PolygonalChain, RejectsANonPositiveThreshold) {
  EXPECT_THAT([] { validate(PolygonalChainParams{0.0, false}); },
              ThrowsMessage<ConfigError>(HasSubstr("laser.polygonal_chain.split_threshold")));
}

}  // namespace
}  // namespace vsnav::laser
