#include "vsnav/geometry/polyline.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace vsnav::geometry {
namespace {

TEST(Polyline, SignedAreaIsPositiveCounterClockwise) {
  EXPECT_DOUBLE_EQ(signed_triangle_area({0, 0}, {1, 0}, {0, 1}), 0.5);
  EXPECT_DOUBLE_EQ(signed_triangle_area({0, 0}, {0, 1}, {1, 0}), -0.5);
  EXPECT_DOUBLE_EQ(signed_triangle_area({0, 0}, {1, 1}, {2, 2}), 0.0);
  EXPECT_NEAR(signed_triangle_area({1, 1}, {4, 1}, {1, 3}), 3.0, 1e-15);
}

TEST(Polyline, PointSegmentDistanceUsesTheNearestPartOfTheSegment) {
  const Eigen::Vector2d a(0, 0);
  const Eigen::Vector2d b(2, 0);
  EXPECT_DOUBLE_EQ(point_segment_distance({1, 0.5}, a, b), 0.5);       // beside the interior
  EXPECT_DOUBLE_EQ(point_segment_distance({-3, 4}, a, b), 5.0);        // beyond a
  EXPECT_DOUBLE_EQ(point_segment_distance({5, -4}, a, b), 5.0);        // beyond b
  EXPECT_DOUBLE_EQ(point_segment_distance({3, 4}, a, a), 5.0);         // degenerate segment
  EXPECT_LT((closest_point_on_segment({1.5, -2}, a, b) - Eigen::Vector2d(1.5, 0)).norm(), 1e-15);
}

TEST(Polyline, LengthSumsTheSegments) {
  const std::vector<Eigen::Vector2d> points{{0, 0}, {3, 4}, {3, 0}};
  EXPECT_DOUBLE_EQ(polyline_length(points), 9.0);
  EXPECT_DOUBLE_EQ(polyline_length(std::vector<Eigen::Vector2d>{{1, 1}}), 0.0);
}

}  // namespace
}  // namespace vsnav::geometry
