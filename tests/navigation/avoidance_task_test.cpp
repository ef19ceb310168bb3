#include "vsnav/navigation/avoidance_task.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "test_scans.hpp"
#include "vsnav/control/avoidance_blending.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/laser/collision_prediction.hpp"
#include "vsnav/navigation/contact_prediction.hpp"
#include "vsnav/navigation/obstacle_sensing.hpp"
#include "vsnav/sim/laser_simulator.hpp"
#include "vsnav/sim/world.hpp"

namespace {

using vsnav::geometry::Pose2;
using vsnav::navigation::AvoidanceInputs;
using vsnav::navigation::AvoidanceOutput;
using vsnav::navigation::AvoidanceTask;
using vsnav::navigation::Command;
using vsnav::navigation::MotionEstimate;
using vsnav::navigation::NavigatorConfig;
using vsnav::navigation::ObstacleSensing;
using vsnav::navigation::ObstacleView;

const Pose2 kRobotTLaser{0.15, 0.0, 0.0};

// A room without walls and one cylinder of 0.3 m radius at (2, 0): the obstacle on the robot's way to the goal.
vsnav::sim::World cylinder_world() {
  vsnav::sim::World world;
  world.obstacles.push_back(vsnav::sim::CylinderObstacle{Eigen::Vector2d(2.0, 0.0), 0.3, 1.0});
  return world;
}

// The goal task of these tests: towards the goal point at 0.2 m/s, turning to face it.
Command towards(const Pose2& goal, const Pose2& world_T_robot) {
  const Eigen::Vector2d to_goal = goal.translation() - world_T_robot.translation();
  const double bearing = vsnav::geometry::wrap_angle(std::atan2(to_goal.y(), to_goal.x()) - world_T_robot.theta);
  return {0.2, std::clamp(1.0 * bearing, -1.0, 1.0)};
}

// One tick of the sense stage and the avoidance, the robot's odometry exact, the dangerous obstacle the first one
// the goal task's motion (held) would touch with the footprint grown by the prediction margin, as the navigator's.
struct AvoidanceLoop {
  explicit AvoidanceLoop(const NavigatorConfig& navigator, vsnav::sim::World scene = cylinder_world())
      : config(navigator),
        world(std::move(scene)),
        laser(world, vsnav::sim::LaserConfig{}),
        sensing(navigator.laser, kRobotTLaser, navigator.safety),
        task(navigator.avoidance, 2.0 * (navigator.robot.radius + navigator.safety.margin.min_clearance)) {}

  AvoidanceOutput tick(double stamp, const Pose2& world_T_robot, const Pose2& goal, const Command& goal_command) {
    MotionEstimate motion;
    motion.stamp = stamp;
    motion.odom_T_robot = world_T_robot;
    motion.valid = true;
    const ObstacleView view = sensing.update(
        vsnav::navigation::testscans::simulated_scan(laser, world_T_robot * kRobotTLaser, stamp), stamp, motion);
    const vsnav::laser::ControlFunction hold = [goal_command](const Pose2&, double) { return goal_command; };
    const std::optional<vsnav::laser::PredictedContact> contact = vsnav::navigation::predict_contact(
        view, hold, vsnav::laser::Footprint::disk(config.robot.radius + config.safety.prediction_margin),
        config.safety.prediction, prediction_buffer);
    AvoidanceInputs inputs;
    inputs.stamp = stamp;
    inputs.odom_T_robot = world_T_robot;
    if (contact) {
      inputs.dangerous_obstacle = contact->obstacle;
    }
    inputs.goal_T_robot = goal.inverse() * world_T_robot;
    inputs.goal_angular = goal_command.angular;
    return task.update(view, inputs);
  }

  NavigatorConfig config;
  vsnav::sim::World world;
  vsnav::sim::LaserRayCaster laser;
  ObstacleSensing sensing;
  AvoidanceTask task;
  vsnav::laser::PointGroups prediction_buffer;
};

double clearance(const vsnav::sim::World& world, const Pose2& world_T_robot) {
  return vsnav::sim::signed_distance_to_obstacle(world_T_robot.translation(), world.obstacles.front());
}

TEST(AvoidanceTask, GoesRoundTheObstacleOnTheGoalsSideAlongItsEnvelopeAndHandsBackToTheGoal) {
  const NavigatorConfig config;
  AvoidanceLoop loop(config);
  // The straight way to the goal passes 0.2 m from the cylinder, on its left: round it clockwise (the obstacle on
  // the robot's right).
  const Pose2 goal{4.5, 1.0, 0.0};
  Pose2 pose{0.0, 0.0, 0.0};
  double max_lambda = 0.0;
  double min_clearance = std::numeric_limits<double>::infinity();
  std::optional<double> y_abreast;
  AvoidanceOutput last;
  for (int k = 0; k < 400 && (pose.translation() - goal.translation()).norm() > 0.1; ++k) {
    const Command goal_command = towards(goal, pose);
    last = loop.tick(0.1 * k, pose, goal, goal_command);
    max_lambda = std::max(max_lambda, last.lambda);
    if (last.avoiding) {
      EXPECT_TRUE(last.clockwise) << k;
      EXPECT_FALSE(last.turning_round) << k;
      EXPECT_EQ(last.obstacle, std::optional<std::size_t>(0)) << k;
    }
    const Command command = vsnav::control::blend(goal_command, last.command, last.lambda);
    const Pose2 next = vsnav::geometry::unicycle_motion(pose, command.linear, command.angular, 0.1);
    if (pose.x < 2.0 && next.x >= 2.0) {
      y_abreast = next.y;
    }
    pose = next;
    min_clearance = std::min(min_clearance, clearance(loop.world, pose));
  }
  EXPECT_GT(max_lambda, 0.9);
  ASSERT_TRUE(y_abreast.has_value());
  EXPECT_GT(*y_abreast, 0.3 + config.avoidance.envelopes.d0 - 0.15);  // on ξ₀ (d₀ = 0.6 m) within 0.15 m
  EXPECT_GT(min_clearance, config.avoidance.envelopes.d0 - 0.15);
  EXPECT_LT((pose.translation() - goal.translation()).norm(), 0.1);
  EXPECT_FALSE(last.avoiding);
  EXPECT_EQ(last.lambda, 0.0);
}

// A long low box along the robot's way, x from 1 to 5 and y from −0.4 to 0, and a cylinder of 0.3 m radius at
// `cylinder`, within the box's envelope ξ₊.
vsnav::sim::World box_then_cylinder(const Eigen::Vector2d& cylinder) {
  vsnav::sim::World world;
  world.obstacles.push_back(vsnav::sim::BoxObstacle{Eigen::Vector2d(3.0, -0.2), Eigen::Vector2d(4.0, 0.4), 0.0, 1.0});
  world.obstacles.push_back(vsnav::sim::CylinderObstacle{cylinder, 0.3, 1.0});
  return world;
}

TEST(AvoidanceTask, AnotherObstacleOnTheGoalsPathAfterTheEscapeIsAvoidedThoughTheFirstOneIsStillNear) {
  const NavigatorConfig config;
  const Pose2 goal{7.0, 1.2, 0.0};
  // Over the box, the goal task heads for the cylinder with the box still within d₊: without the avoidance of the
  // cylinder the robot passes 0.21 m from its surface, its 0.25 m body touching it.
  AvoidanceLoop loop(config, box_then_cylinder({3.5, 1.3}));
  Pose2 pose{0.0, 0.2, 0.0};
  double min_clearance_cylinder = std::numeric_limits<double>::infinity();
  bool escaped_box = false;
  for (int k = 0; k < 600 && (pose.translation() - goal.translation()).norm() > 0.1; ++k) {
    const Command goal_command = towards(goal, pose);
    const AvoidanceOutput output = loop.tick(0.1 * k, pose, goal, goal_command);
    escaped_box = escaped_box || (pose.x > 1.0 && output.lambda == 0.0);
    const Command command = vsnav::control::blend(goal_command, output.command, output.lambda);
    pose = vsnav::geometry::unicycle_motion(pose, command.linear, command.angular, 0.1);
    min_clearance_cylinder = std::min(
        min_clearance_cylinder, vsnav::sim::signed_distance_to_obstacle(pose.translation(), loop.world.obstacles[1]));
  }
  EXPECT_TRUE(escaped_box);
  EXPECT_GT(min_clearance_cylinder, config.avoidance.envelopes.d0 - 0.2);  // measured 0.42 m
  EXPECT_LT((pose.translation() - goal.translation()).norm(), 0.1);
}

// The avoidance of the box from box_then_cylinder under way (the robot heading into it from (0, 0.2)), then the
// robot moved up to `over_the_box` [m] above the box's top face, along it, and to `at`: the obstacle distance of the
// last tick's avoidance.
double avoided_distance_walking_to(const Eigen::Vector2d& at, double over_the_box, const Eigen::Vector2d& cylinder) {
  const NavigatorConfig config;
  AvoidanceLoop loop(config, box_then_cylinder(cylinder));
  const Pose2 goal{7.0, 0.2, 0.0};
  std::vector<Pose2> walk{{0.0, 0.2, 0.0}};
  for (int k = 1; k <= 10; ++k) {
    walk.push_back(Pose2{0.1 * k, 0.2 + 0.1 * k * (over_the_box - 0.2), 0.0});
  }
  for (double x = 1.1; x < at.x(); x += 0.1) {
    walk.push_back(Pose2{x, over_the_box, 0.0});
  }
  walk.push_back(Pose2{at.x(), at.y(), 0.0});
  AvoidanceOutput output;
  for (std::size_t k = 0; k < walk.size(); ++k) {
    output = loop.tick(0.1 * static_cast<double>(k), walk[k], goal, towards(goal, walk[k]));
    EXPECT_TRUE(output.avoiding) << k;
  }
  return output.obstacle_distance.value_or(0.0);
}

TEST(AvoidanceTask, AnotherObstacleWhoseEnvelopeTheRobotIsInWhileOutsideTheAvoidedOnesTakesTheAvoidanceOver) {
  // The cylinder at (2.9, 1.6), 1.3 m above the box: no passage narrower than 2 d₀ between them. At (2.5, 0.85) the
  // box is 0.85 m away, beyond its ξ₀ (d₀ = 0.6 m); the cylinder's surface 0.55 m, inside its ξ₀ and 0.3 m nearer
  // (more than the 0.2 m of the hand-over).
  EXPECT_NEAR(avoided_distance_walking_to({2.5, 0.85}, 0.85, {2.9, 1.6}), 0.55, 0.03);
}

TEST(AvoidanceTask, AnotherObstacleAcrossAPassageNarrowerThanTwoEnvelopesDoesNotTakeTheAvoidanceOver) {
  // The cylinder at (3.6, 0.95): 0.65 m above the box, a passage the avoidance refuses. At (2.8, 0.75) the box is
  // 0.75 m away, the cylinder's surface 0.52 m: the robot is in its ξ₀, but the two are one passage.
  EXPECT_NEAR(avoided_distance_walking_to({2.8, 0.75}, 0.75, {3.6, 0.95}), 0.75, 0.03);
}

TEST(AvoidanceTask, AnotherObstacleLessThanTheHandOverGapNearerDoesNotTakeTheAvoidanceOver) {
  // At (2.9, 0.72) under the cylinder at (2.9, 1.6): the box 0.72 m away, the cylinder's surface 0.58 m, only 0.14 m
  // nearer. Between two obstacles at about the same distance the avoidance keeps the one it has.
  EXPECT_NEAR(avoided_distance_walking_to({2.9, 0.72}, 0.72, {2.9, 1.6}), 0.72, 0.03);
}

TEST(AvoidanceTask, AnAvoidanceThatMakesNoProgressGoesRoundTheOtherWayAfterTheBlockedTimeout) {
  const NavigatorConfig config;
  AvoidanceLoop loop(config);
  const Pose2 goal{4.5, 1.0, 0.0};
  const Pose2 held{1.2, 0.0, 0.2};  // 0.5 m from the cylinder, heading past it: something holds the robot there
  const Command goal_command = towards(goal, held);
  const AvoidanceOutput first = loop.tick(0.0, held, goal, goal_command);
  ASSERT_TRUE(first.avoiding);
  EXPECT_TRUE(first.clockwise);
  double stamp = 0.0;
  AvoidanceOutput output = first;
  while (output.clockwise == first.clockwise && stamp < 10.0) {
    stamp += 0.1;
    output = loop.tick(stamp, held, goal, goal_command);
  }
  EXPECT_FALSE(output.clockwise);
  EXPECT_GT(stamp, config.avoidance.blocked_timeout);
  EXPECT_LT(stamp, config.avoidance.blocked_timeout + 0.5);
  // The reversed avoidance goes on, on the same obstacle.
  output = loop.tick(stamp + 0.1, held, goal, goal_command);
  EXPECT_TRUE(output.avoiding);
  EXPECT_FALSE(output.clockwise);
  EXPECT_EQ(output.obstacle, std::optional<std::size_t>(0));
}

TEST(AvoidanceTask, TheReversedAvoidanceHasTwiceTheBlockedTimeoutItsStartTurnsTheRobotRound) {
  const NavigatorConfig config;
  AvoidanceLoop loop(config);
  const Pose2 goal{4.5, 1.0, 0.0};
  const Pose2 held{1.2, 0.0, 0.2};
  const Command goal_command = towards(goal, held);
  AvoidanceOutput output = loop.tick(0.0, held, goal, goal_command);
  const bool first_way = output.clockwise;
  std::vector<double> reversals;
  for (double stamp = 0.1; stamp < 3.5 * config.avoidance.blocked_timeout; stamp += 0.1) {
    output = loop.tick(stamp, held, goal, goal_command);
    if (output.clockwise != first_way && reversals.size() % 2 == 0) {
      reversals.push_back(stamp);
    } else if (output.clockwise == first_way && reversals.size() % 2 == 1) {
      reversals.push_back(stamp);
    }
  }
  ASSERT_EQ(reversals.size(), 2u);  // turned round once, then back once
  EXPECT_NEAR(reversals[1] - reversals[0], 2.0 * config.avoidance.blocked_timeout, 0.25);
}

// The robot held at `held`, past the cylinder's left with the goal beyond it, until the clockwise avoidance is
// blocked and turns round: the stamp [s] and output of the first tick counter-clockwise.
struct TurnedRound {
  double stamp = 0.0;
  AvoidanceOutput output;
};

TurnedRound hold_until_turned_round(AvoidanceLoop& loop, const Pose2& goal, const Pose2& held) {
  TurnedRound turned{0.0, loop.tick(0.0, held, goal, towards(goal, held))};
  EXPECT_TRUE(turned.output.clockwise);  // the goal's side
  while (turned.output.clockwise && turned.stamp < 10.0) {
    turned.stamp += 0.1;
    turned.output = loop.tick(turned.stamp, held, goal, towards(goal, held));
  }
  EXPECT_FALSE(turned.output.clockwise);
  return turned;
}

TEST(AvoidanceTask, AnAvoidanceTurningTheRobotRoundMakesProgressByTurning) {
  const NavigatorConfig config;
  AvoidanceLoop loop(config);
  const Pose2 goal{4.5, 1.0, 0.0};
  Pose2 pose{1.2, 0.0, 2.2};
  auto [stamp, output] = hold_until_turned_round(loop, goal, pose);
  // Facing north-west, against the counter-clockwise way round (south), held where it is and its turn slowed to
  // 0.1 rad/s (a margin holding it): three blocked timeouts long the avoidance turns the robot round, and that way
  // is not blocked.
  const double turned_at = stamp;
  while (stamp < turned_at + 3.0 * config.avoidance.blocked_timeout) {
    ASSERT_TRUE(output.turning_round) << stamp;
    pose = vsnav::geometry::unicycle_motion(pose, 0.0, output.command.angular < 0.0 ? -0.1 : 0.1, 0.1);
    stamp += 0.1;
    output = loop.tick(stamp, pose, goal, towards(goal, pose));
    ASSERT_TRUE(output.avoiding) << stamp;
    ASSERT_FALSE(output.clockwise) << stamp;
  }
}

TEST(AvoidanceTask, TurningBackAndForthInPlaceIsProgressForAQuarterTurnOnly) {
  const NavigatorConfig config;
  AvoidanceLoop loop(config);
  const Pose2 goal{4.5, 1.0, 0.0};
  double stamp = hold_until_turned_round(loop, goal, Pose2{1.2, 0.0, 1.0}).stamp;
  // Held where it is, facing north-east against the new way round (south), the cylinder in the laser's view, the
  // robot turns 0.3 rad to one side and back, over and over: past a quarter turn of such progress the way is
  // blocked after twice the timeout, and turns round again.
  const double turned_at = stamp;
  std::optional<double> reversed_at;
  while (!reversed_at && stamp < turned_at + 10.0 * config.avoidance.blocked_timeout) {
    stamp += 0.1;
    const Pose2 pose{1.2, 0.0, 1.0 + 0.3 * std::sin(stamp - turned_at)};
    const AvoidanceOutput output = loop.tick(stamp, pose, goal, towards(goal, pose));
    ASSERT_TRUE(output.avoiding) << stamp;
    if (output.clockwise) {
      reversed_at = stamp;
    } else {
      ASSERT_TRUE(output.turning_round) << stamp;
    }
  }
  ASSERT_TRUE(reversed_at.has_value());
  EXPECT_GT(*reversed_at - turned_at, 2.0 * config.avoidance.blocked_timeout);
  EXPECT_LT(*reversed_at - turned_at, 5.0 * config.avoidance.blocked_timeout);
}

TEST(AvoidanceTask, ANewAvoidanceOfTheSameObstacleDoesNotGoTheWayRoundThatWasBlocked) {
  const NavigatorConfig config;
  AvoidanceLoop loop(config);
  const Pose2 goal{4.5, 1.0, 0.0};
  const Pose2 held{1.2, 0.0, 0.2};
  double stamp = hold_until_turned_round(loop, goal, held).stamp;
  const Pose2 out_of_reach{0.55, 0.0, 0.2};  // 1.15 m from the cylinder, beyond d₊: the avoidance ends
  stamp += 0.1;
  EXPECT_FALSE(loop.tick(stamp, out_of_reach, goal, towards(goal, out_of_reach)).avoiding);
  stamp += 0.1;
  const AvoidanceOutput output = loop.tick(stamp, held, goal, towards(goal, held));  // back, heading for it again
  EXPECT_TRUE(output.avoiding);
  EXPECT_FALSE(output.clockwise);
}

TEST(AvoidanceTask, TurnedRoundTheRobotTurnsToTheNewWayAtLambdaOneWithoutEscaping) {
  const NavigatorConfig config;
  AvoidanceLoop loop(config);
  const Pose2 goal{4.5, 1.0, 0.0};
  Pose2 pose{1.2, 0.0, 0.2};  // held past the cylinder's left, the cylinder on its right
  auto [stamp, output] = hold_until_turned_round(loop, goal, pose);
  // Counter-clockwise now, facing against that way: it turns right, the cylinder sweeping across the laser's front,
  // at λ = 1 (the goal task turning right of the avoidance is no escape while the robot faces the other way).
  for (int k = 0; k < 10 && std::abs(vsnav::geometry::wrap_angle(pose.theta)) < 2.0; ++k) {
    EXPECT_LT(output.command.angular, 0.0) << k;
    EXPECT_EQ(output.lambda, 1.0) << k;
    pose = vsnav::geometry::unicycle_motion(pose, 0.0, output.command.angular, 0.1);
    stamp += 0.1;
    output = loop.tick(stamp, pose, goal, towards(goal, pose));
  }
}

TEST(AvoidanceTask, TurnedRoundAndFacingAwayFromTheObstacleTheRobotTurnsBackThroughItsSideNotTheShorterWay) {
  const NavigatorConfig config;
  AvoidanceLoop loop(config);
  const Pose2 goal{4.5, 1.0, 0.0};
  double stamp = hold_until_turned_round(loop, goal, Pose2{1.2, 0.0, 0.2}).stamp;
  // Facing north-west (2.2 rad), the counter-clockwise way round south (−π/2): the shorter turn, left through west,
  // would take the cylinder out of the laser's view. It turns right, through east, where the cylinder is.
  const Pose2 facing_away{1.2, 0.0, 2.2};
  stamp += 0.1;
  const AvoidanceOutput output = loop.tick(stamp, facing_away, goal, towards(goal, facing_away));
  ASSERT_TRUE(output.avoiding);
  EXPECT_FALSE(output.clockwise);
  EXPECT_TRUE(output.turning_round);
  EXPECT_LT(output.command.angular, 0.0);
}

TEST(AvoidanceTask, NothingDangerousIsNoAvoidance) {
  const NavigatorConfig config;
  AvoidanceLoop loop(config);
  const Pose2 goal{0.0, 4.0, 1.5707963267948966};
  const Pose2 pose{0.0, 0.0, 1.5707963267948966};  // heading away from the cylinder
  const AvoidanceOutput output = loop.tick(0.0, pose, goal, towards(goal, pose));
  EXPECT_FALSE(output.avoiding);
  EXPECT_EQ(output.lambda, 0.0);
  EXPECT_EQ(output.command.linear, 0.0);
  EXPECT_EQ(output.command.angular, 0.0);
}

// The cylinder at (2, 0) and another at (2, 1.2): between them 0.6 m, under the 0.7 m the robot needs (its
// 0.5 m and the margin of 0.1 m on each side).
vsnav::sim::World two_cylinders_0_6_m_apart() {
  vsnav::sim::World world = cylinder_world();
  world.obstacles.push_back(vsnav::sim::CylinderObstacle{Eigen::Vector2d(2.0, 1.2), 0.3, 1.0});
  return world;
}

TEST(AvoidanceTask, APassageTooNarrowIsNotEnteredTheAvoidanceGoesRoundTheObstacleAcrossOnItsFarSide) {
  const NavigatorConfig config;
  AvoidanceLoop loop(config, two_cylinders_0_6_m_apart());
  const Pose2 goal{4.5, 1.0, 0.0};
  const Pose2 at_the_gap{1.75, 0.6, 0.0};  // the margin holds the robot there: 0.1 m from both
  const Command goal_command = towards(goal, at_the_gap);
  const AvoidanceOutput refused = loop.tick(0.0, at_the_gap, goal, goal_command);
  EXPECT_TRUE(refused.avoiding);
  EXPECT_FALSE(refused.no_way_through.has_value());
  EXPECT_EQ(refused.command.linear, 0.0);
  const AvoidanceOutput far_side = loop.tick(0.1, at_the_gap, goal, goal_command);
  EXPECT_TRUE(far_side.avoiding);
  EXPECT_FALSE(far_side.no_way_through.has_value());
  EXPECT_EQ(far_side.obstacle, std::optional<std::size_t>(1));  // the upper cylinder, the later in beam order
  EXPECT_TRUE(far_side.clockwise);                              // up its left side, away from the gap
  EXPECT_GT(far_side.command.linear, 0.0);
}

TEST(AvoidanceTask, ARefusedPassageForgetsTheWayRoundBlockedOnTheWayToIt) {
  const NavigatorConfig config;
  AvoidanceLoop loop(config, two_cylinders_0_6_m_apart());
  // The goal below to the right: the lower cylinder is gone round below it (counter-clockwise). Held there, that
  // way is blocked and the avoidance turns round, up towards the gap between the cylinders.
  const Pose2 goal{4.5, -1.0, 0.0};
  const Pose2 held{1.2, 0.0, -0.2};
  double stamp = 0.0;
  AvoidanceOutput output = loop.tick(stamp, held, goal, towards(goal, held));
  ASSERT_TRUE(output.avoiding);
  ASSERT_FALSE(output.clockwise);
  while (!output.clockwise && stamp < 10.0) {
    stamp += 0.1;
    output = loop.tick(stamp, held, goal, towards(goal, held));
  }
  ASSERT_TRUE(output.clockwise);
  // At the gap, 0.6 m wide, the passage is refused.
  const Pose2 at_the_gap{1.75, 0.6, 0.0};
  stamp += 0.1;
  output = loop.tick(stamp, at_the_gap, goal, towards(goal, at_the_gap));
  ASSERT_TRUE(output.avoiding);
  ASSERT_EQ(output.command.linear, 0.0);
  // Out of reach, the avoidance ends; back where the robot was blocked, a new avoidance of the lower cylinder goes
  // round on the goal's side again: the way round from the refused passage starts afresh (route 35 of the route
  // batch: the way over a box, blocked beside a door's jamb on the way to the passage below it, kept the robot
  // from the only way through).
  const Pose2 out_of_reach{0.3, -0.2, -0.2};
  stamp += 0.1;
  EXPECT_FALSE(loop.tick(stamp, out_of_reach, goal, towards(goal, out_of_reach)).avoiding);
  stamp += 0.1;
  output = loop.tick(stamp, held, goal, towards(goal, held));
  EXPECT_TRUE(output.avoiding);
  EXPECT_EQ(output.obstacle, std::optional<std::size_t>(0));
  EXPECT_FALSE(output.clockwise);
}

TEST(AvoidanceTask, ComingBackToAPassageFromBothSidesIsNoWayThroughWithTheWidthsInTheReason) {
  const NavigatorConfig config;
  AvoidanceLoop loop(config, two_cylinders_0_6_m_apart());
  const Pose2 goal{4.5, 1.0, 0.0};
  const Pose2 at_the_gap{1.75, 0.6, 0.0};
  const Command goal_command = towards(goal, at_the_gap);
  // Held at the gap: each way round is blocked and reverses after the blocked timeout, back towards the gap.
  AvoidanceOutput output;
  std::vector<std::size_t> gone_round;
  double stamp = 0.0;
  while (!output.no_way_through && stamp < 20.0) {
    output = loop.tick(stamp, at_the_gap, goal, goal_command);
    if (output.obstacle && (gone_round.empty() || gone_round.back() != *output.obstacle)) {
      gone_round.push_back(*output.obstacle);
    }
    stamp += 0.1;
  }
  ASSERT_TRUE(output.no_way_through.has_value());
  EXPECT_EQ(gone_round, (std::vector<std::size_t>{1, 0}));  // the obstacle across, then the other side
  EXPECT_GT(stamp, 2.0 * config.avoidance.blocked_timeout);
  EXPECT_FALSE(output.avoiding);
  EXPECT_THAT(*output.no_way_through, testing::HasSubstr("no way through"));
  // From the first cylinder's surface nearest the robot, its returns round it towards the second: the narrowest is
  // 0.6 m, from the point nearest the robot 0.63 m.
  EXPECT_THAT(*output.no_way_through, testing::ContainsRegex("passage 0\\.6[0-2][0-9] m wide"));
  EXPECT_THAT(*output.no_way_through, testing::HasSubstr("= 0.700 m"));
}

}  // namespace
