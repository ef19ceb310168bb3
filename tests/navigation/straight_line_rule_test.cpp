#include "vsnav/navigation/straight_line_rule.hpp"

#include <gtest/gtest.h>

#include <optional>

namespace {

using vsnav::geometry::Pose2;
using vsnav::navigation::StraightLineRule;

TEST(StraightLineRule, HoldsTheRobotUntilTheAvoidanceTurnsHarderTheSameWayAsTheLineLaw) {
  StraightLineRule rule({1.0}, 0.2, 0.1);
  rule.start(Pose2{}, Eigen::Vector2d(4.0, 0.0));  // the line: the x axis
  // Left of the line, heading along it: the line law turns right (ω_virtual < 0).
  const Pose2 left_of_line{1.0, 0.5, 0.0};
  EXPECT_FALSE(rule.lambda_bound(1.0, 0.5, left_of_line).has_value());    // the avoidance turns left
  EXPECT_FALSE(rule.lambda_bound(1.0, -1e-4, left_of_line).has_value());  // right, but less than the line law
  const std::optional<double> released = rule.lambda_bound(1.0, -2.0, left_of_line);
  ASSERT_TRUE(released.has_value());
  EXPECT_NEAR(*released, 0.9, 1e-12);
  // Once released, λ ramps down by release_step per tick whatever the avoidance does, to 0.
  EXPECT_NEAR(*rule.lambda_bound(1.0, 0.5, left_of_line), 0.8, 1e-12);
  for (int tick = 0; tick < 20; ++tick) {
    rule.lambda_bound(1.0, 0.5, left_of_line);
  }
  EXPECT_EQ(*rule.lambda_bound(1.0, 0.5, left_of_line), 0.0);
  // A new avoidance starts held again.
  rule.start(Pose2{}, std::nullopt);
  EXPECT_FALSE(rule.lambda_bound(1.0, 0.5, left_of_line).has_value());
}

TEST(StraightLineRule, TheLineRunsTowardsTheGoalFromWhereTheAvoidanceStarted) {
  StraightLineRule rule({1.0}, 0.2, 0.1);
  rule.start(Pose2{1.0, 1.0, 0.0}, Eigen::Vector2d(0.0, 3.0));  // the goal to the left: the line x = 1
  // On the line, heading along it: ω_virtual = 0, no avoidance turn exceeds it with its sign.
  EXPECT_FALSE(rule.lambda_bound(1.0, 1.0, Pose2{1.0, 2.0, 1.5707963267948966}).has_value());
  EXPECT_FALSE(rule.lambda_bound(1.0, -1.0, Pose2{1.0, 2.0, 1.5707963267948966}).has_value());
}

}  // namespace
