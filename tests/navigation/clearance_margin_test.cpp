#include "vsnav/navigation/clearance_margin.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using vsnav::geometry::Pose2;
using vsnav::laser::PointGroups;
using vsnav::navigation::ClearanceMarginParams;
using vsnav::navigation::Command;
using vsnav::navigation::keep_clearance_margin;
using vsnav::navigation::turn_along_margin;

constexpr double kMarginTestRadius = 0.25;

// A wall across the x axis at `x` [m], points every centimetre from y = −1 to 1.
PointGroups wall_at(double x) {
  PointGroups wall;
  for (int i = -100; i <= 100; ++i) {
    wall.add_point({x, 0.01 * i});
  }
  wall.close_group();
  return wall;
}

double speed_towards_wall_at(double x, double linear = 0.3) {
  return keep_clearance_margin({linear, 0.0}, Pose2{}, kMarginTestRadius, wall_at(x), ClearanceMarginParams{}, {}).linear;
}

TEST(ClearanceMargin, TheSpeedFallsAsTheClearanceAheadFallsAndIsZeroAtTheMargin) {
  // Margin 0.10 m, slow-down 1.5 s: at 0.3 m/s the slowing starts 0.45 m before the margin, 0.8 m from the centre.
  EXPECT_DOUBLE_EQ(speed_towards_wall_at(1.0), 0.3);
  double previous = 0.3;
  for (const double x : {0.75, 0.6, 0.5, 0.4, 0.36}) {
    const double speed = speed_towards_wall_at(x);
    EXPECT_LT(speed, previous) << x;
    EXPECT_NEAR(speed, (x - kMarginTestRadius - 0.10) / 1.5, 1e-3) << x;  // the distance left over the slow-down time
    previous = speed;
  }
  EXPECT_EQ(speed_towards_wall_at(0.34), 0.0);  // inside the margin, moving closer
}

TEST(ClearanceMargin, InsideTheMarginTheRobotMayMoveAwayOrAlongButNotCloser) {
  const PointGroups wall = wall_at(0.3);  // 5 cm from the body
  const ClearanceMarginParams params;
  EXPECT_EQ(keep_clearance_margin({0.2, 0.0}, Pose2{}, kMarginTestRadius, wall, params, {}).linear, 0.0);
  EXPECT_EQ(keep_clearance_margin({-0.2, 0.0}, Pose2{}, kMarginTestRadius, wall, params, {}).linear, -0.2);
  const Pose2 along{0.0, 0.0, 1.5707963267948966};  // facing +y, the wall on the right
  EXPECT_EQ(keep_clearance_margin({0.2, 0.0}, along, kMarginTestRadius, wall, params, {}).linear, 0.2);
}

TEST(ClearanceMargin, KeepsTheTurnAndAnythingFarAway) {
  const Command command = keep_clearance_margin({0.3, 0.4}, Pose2{}, kMarginTestRadius, wall_at(0.4), {}, {});
  EXPECT_LT(command.linear, 0.3);
  EXPECT_EQ(command.angular, 0.4);
  EXPECT_EQ(keep_clearance_margin({0.3, 0.0}, Pose2{}, kMarginTestRadius, PointGroups{}, {}, {}).linear, 0.3);
}

TEST(ClearanceMargin, InsideTheMarginTheTurnIsToTheNearerWayAlongTheNearestPoint) {
  const PointGroups wall = wall_at(0.33);  // 0.08 m from the body: inside the 0.10 m margin
  const ClearanceMarginParams params;
  for (const double heading : {-0.6, -0.2, 0.3, 1.2}) {
    const auto turn = turn_along_margin({0.2, 0.0}, Pose2{0.0, 0.0, heading}, kMarginTestRadius, wall, params);
    ASSERT_TRUE(turn.has_value()) << heading;
    // Along the wall (±π/2), on the side the robot is heading to.
    EXPECT_NEAR(heading + *turn, heading > 0.0 ? M_PI / 2.0 : -M_PI / 2.0, 1e-2) << heading;
  }
  // Backing towards it: the direction of travel is the rear.
  const auto back = turn_along_margin({-0.2, 0.0}, Pose2{0.0, 0.0, M_PI - 0.3}, kMarginTestRadius, wall, params);
  ASSERT_TRUE(back.has_value());
  EXPECT_NEAR(*back, 0.3 - M_PI / 2.0, 1e-2);
}

TEST(ClearanceMargin, TurningRoundACommandTurningTheOtherWayIsTurnedToTheOtherWayAlongTheNearestPoint) {
  const PointGroups wall = wall_at(0.33);
  const ClearanceMarginParams params;
  // Heading 0.3 rad into the wall: the nearer way along it is +π/2. Turning round (through the obstacle's side),
  // a command turning right is turned to −π/2, as it turns: the guard does not turn it back.
  const auto nearer = turn_along_margin({0.2, 0.5}, Pose2{0.0, 0.0, 0.3}, kMarginTestRadius, wall, params, true);
  ASSERT_TRUE(nearer.has_value());
  EXPECT_NEAR(0.3 + *nearer, M_PI / 2.0, 1e-2);
  const auto turning_right =
      turn_along_margin({0.2, -0.8}, Pose2{0.0, 0.0, 0.3}, kMarginTestRadius, wall, params, true);
  ASSERT_TRUE(turning_right.has_value());
  EXPECT_NEAR(0.3 + *turning_right, -M_PI / 2.0, 1e-2);
}

TEST(ClearanceMargin, NotTurningRoundACommandTurningTheOtherWayIsStillTurnedTheNearerWay) {
  // A law regulating on its path may turn right for a moment; turned round for it the robot would face back.
  const auto turn = turn_along_margin({0.2, -0.8}, Pose2{0.0, 0.0, 0.3}, kMarginTestRadius, wall_at(0.33),
                                      ClearanceMarginParams{});
  ASSERT_TRUE(turn.has_value());
  EXPECT_NEAR(0.3 + *turn, M_PI / 2.0, 1e-2);
}

TEST(ClearanceMargin, NoTurnOutsideTheMarginMovingAwayOrAtRest) {
  const ClearanceMarginParams params;
  EXPECT_FALSE(turn_along_margin({0.2, 0.0}, Pose2{}, kMarginTestRadius, wall_at(0.4), params).has_value());
  EXPECT_FALSE(turn_along_margin({-0.2, 0.0}, Pose2{}, kMarginTestRadius, wall_at(0.33), params).has_value());
  EXPECT_FALSE(turn_along_margin({0.0, 0.5}, Pose2{}, kMarginTestRadius, wall_at(0.33), params).has_value());
  EXPECT_FALSE(turn_along_margin({0.2, 0.0}, Pose2{}, kMarginTestRadius, PointGroups{}, params).has_value());
}

}  // namespace
