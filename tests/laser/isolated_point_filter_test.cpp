#include "vsnav/laser/isolated_point_filter.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "laser/scan_scenes.hpp"
#include "vsnav/error.hpp"

namespace vsnav::laser {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::vector<ScanPoint> wall_points() {
  return valid_points(testutil::cast_scan(testutil::Scene().polyline({{2.0, -3.0}, {2.0, 3.0}})));
}

TEST(IsolatedPointFilter, KeepsEveryPointOfASmoothWall) {
  const auto points = wall_points();
  EXPECT_EQ(remove_isolated_points(points).size(), points.size());
}

TEST(IsolatedPointFilter, RemovesAReturnThatJumpsFromBothNeighbours) {
  auto points = wall_points();
  const std::size_t spike = points.size() / 2;
  points[spike].position *= 0.5;  // a return 1 m in front of the wall
  const auto kept = remove_isolated_points(points);
  EXPECT_EQ(kept.size(), points.size() - 1);
  for (const ScanPoint& p : kept) {
    EXPECT_NEAR(p.position.x(), 2.0, 1e-9);
  }
}

TEST(IsolatedPointFilter, KeepsAPointCloseToOneNeighbourOnly) {
  // The end of a wall before a jump: far from its next neighbour, close to its previous one.
  const std::vector<ScanPoint> points{{{1.0, 0.0}, 1.0, 0.0}, {{1.0, 0.05}, 1.0, 0.05}, {{3.0, 0.2}, 3.0, 0.07}};
  const auto kept = remove_isolated_points(points);
  ASSERT_EQ(kept.size(), 2U);
  EXPECT_DOUBLE_EQ(kept[1].position.y(), 0.05);
}

TEST(IsolatedPointFilter, RemovesAnEndPointFarFromItsOnlyNeighbour) {
  const std::vector<ScanPoint> points{{{1.0, 0.0}, 1.0, 0.0}, {{2.0, 0.1}, 2.0, 0.05}, {{2.0, 0.15}, 2.0, 0.07}};
  EXPECT_EQ(remove_isolated_points(points).size(), 2U);
}

TEST(IsolatedPointFilter, RemovesSaltAndPepperOffAWall) {
  std::mt19937_64 rng(7);
  auto scan = testutil::cast_scan(testutil::Scene().polyline({{2.0, -3.0}, {2.0, 3.0}}));
  const std::size_t wall_returns = valid_points(scan).size();
  testutil::add_salt_pepper_and_nan(scan, 0.05, rng);
  const auto kept = remove_isolated_points(valid_points(scan));
  std::size_t off_wall = 0;
  for (const ScanPoint& p : kept) {
    off_wall += std::abs(p.position.x() - 2.0) > 0.1 ? 1 : 0;
  }
  EXPECT_EQ(off_wall, 0U);
  // 10 % of the wall's beams are replaced (5 % salt, 5 % NaN); the rest survives.
  EXPECT_GE(static_cast<double>(kept.size()), 0.85 * static_cast<double>(wall_returns));
}

TEST(IsolatedPointFilter, RejectsANonPositiveThreshold) {
  EXPECT_THAT([] { validate(IsolatedPointFilterParams{0.0}); },
              ThrowsMessage<ConfigError>(HasSubstr("laser.filter.isolated_point_threshold")));
}

}  // namespace
}  // namespace vsnav::laser
