#include "vsnav/laser/point_groups.hpp"

#include <gtest/gtest.h>

namespace vsnav::laser {
namespace {

PointGroups three_groups() {
  PointGroups groups;
  groups.add_group(std::vector<Eigen::Vector2d>{{1, 0}, {2, 0}});
  groups.add_group(std::vector<Eigen::Vector2d>{{3, 0}});
  groups.add_point({4, 0});
  groups.add_point({5, 0});
  groups.close_group();
  return groups;
}

TEST(PointGroups, KeepsGroupsInTheOrderTheyWereAdded) {
  const PointGroups groups = three_groups();
  ASSERT_EQ(groups.size(), 3U);
  EXPECT_EQ(groups[0].size(), 2U);
  EXPECT_EQ(groups[1][0], Eigen::Vector2d(3, 0));
  EXPECT_EQ(groups[2][1], Eigen::Vector2d(5, 0));
  EXPECT_EQ(groups.all_points().size(), 5U);
}

TEST(PointGroups, JoiningTheLastToTheFirstPutsTheLastGroupsPointsFirst) {
  PointGroups groups = three_groups();
  groups.join_last_to_first();
  ASSERT_EQ(groups.size(), 2U);
  ASSERT_EQ(groups[0].size(), 4U);
  EXPECT_EQ(groups[0][0], Eigen::Vector2d(4, 0));
  EXPECT_EQ(groups[0][1], Eigen::Vector2d(5, 0));
  EXPECT_EQ(groups[0][2], Eigen::Vector2d(1, 0));
  EXPECT_EQ(groups[0][3], Eigen::Vector2d(2, 0));
  ASSERT_EQ(groups[1].size(), 1U);
  EXPECT_EQ(groups[1][0], Eigen::Vector2d(3, 0));
}

TEST(PointGroups, JoiningNeedsTwoGroups) {
  PointGroups groups;
  groups.add_group(std::vector<Eigen::Vector2d>{{1, 0}});
  groups.join_last_to_first();
  EXPECT_EQ(groups.size(), 1U);
}

TEST(PointGroups, ClearKeepsNothing) {
  PointGroups groups = three_groups();
  groups.clear();
  EXPECT_TRUE(groups.empty());
  EXPECT_TRUE(groups.all_points().empty());
}

}  // namespace
}  // namespace vsnav::laser
