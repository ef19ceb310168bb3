#include "vsnav/navigation/narrow_passage.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using vsnav::laser::PointGroups;
using vsnav::navigation::passage_half_width;

constexpr double kD0 = 0.6;

// Group 0: a post's boundary point at the origin (the avoided obstacle); group 1: a wall along y = `wall_y`.
PointGroups post_and_wall(double wall_y) {
  PointGroups groups;
  groups.add_point({0.0, 0.0});
  groups.close_group();
  for (int i = -200; i <= 200; ++i) {
    groups.add_point({0.01 * i, wall_y});
  }
  groups.close_group();
  return groups;
}

TEST(NarrowPassage, TheMiddleIsHalfTheWidthWhereverTheRobotStandsInIt) {
  const PointGroups groups = post_and_wall(0.875);
  for (const double y : {0.3, 0.4375, 0.55}) {
    const auto half = passage_half_width({0.0, y}, {0.0, 0.0}, groups, 0, nullptr, kD0);
    ASSERT_TRUE(half.has_value()) << y;
    EXPECT_NEAR(*half, 0.4375, 1e-9) << y;
  }
}

TEST(NarrowPassage, APassageWiderThanTwoEnvelopesIsNone) {
  EXPECT_FALSE(passage_half_width({0.0, 0.5}, {0.0, 0.0}, post_and_wall(1.21), 0, nullptr, kD0).has_value());
  EXPECT_TRUE(passage_half_width({0.0, 0.5}, {0.0, 0.0}, post_and_wall(1.19), 0, nullptr, kD0).has_value());
}

TEST(NarrowPassage, OnlyWhatIsAcrossCountsNotTheAvoidedObstacleOrWhatIsBeside) {
  PointGroups groups;
  groups.add_point({0.0, 0.0});
  groups.add_point({0.05, 0.6});  // the avoided obstacle's own point, across from the robot: not the other side
  groups.close_group();
  groups.add_point({0.5, 0.45});  // beside the robot, 84° off the normal
  groups.close_group();
  EXPECT_FALSE(passage_half_width({0.0, 0.4}, {0.0, 0.0}, groups, 0, nullptr, kD0).has_value());
}

TEST(NarrowPassage, RememberedPointsCloseAPassageToo) {
  PointGroups post;
  post.add_point({0.0, 0.0});
  post.close_group();
  PointGroups remembered;
  remembered.add_point({0.1, 0.9});  // 6° off the normal through the robot
  remembered.close_group();
  const auto half = passage_half_width({0.0, 0.4}, {0.0, 0.0}, post, 0, &remembered, kD0);
  ASSERT_TRUE(half.has_value());
  EXPECT_NEAR(*half, 0.5 * (0.4 + std::hypot(0.1, 0.5)), 1e-9);
}

}  // namespace
