#include "vsnav/navigation/safety_guard.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>

#include "test_scans.hpp"
#include "vsnav/navigation/obstacle_sensing.hpp"
#include "vsnav/navigation/walker_evasion.hpp"

namespace {

using vsnav::geometry::Pose2;
using vsnav::navigation::Command;
using vsnav::navigation::MotionEstimate;
using vsnav::navigation::NavigatorConfig;
using vsnav::navigation::ObstacleSensing;
using vsnav::navigation::ObstacleView;
using vsnav::navigation::SafetyGuard;
using vsnav::navigation::SeparatedObstacles;
using vsnav::navigation::WalkerEvasion;

// A 240° scan, noise-free, of a wall across the laser's x axis `distance` [m] ahead (nothing beyond range).
vsnav::laser::LaserScan wall_scan(double stamp, double distance) {
  vsnav::laser::LaserScan scan = vsnav::navigation::testscans::urg_scan(stamp);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double c = std::cos(scan.beam_angle(i));
    if (c > 1e-3) {
      scan.ranges[i] = distance / c;
    }
  }
  return scan;
}

// What the sense stage makes of `scan` for the robot at rest at the origin, its laser 0.15 m ahead of its axis,
// `age` [s] after the scan was taken.
struct SensedScan {
  SensedScan(const NavigatorConfig& config, const vsnav::laser::LaserScan& scan, double age = 0.0)
      : sensing(config.laser, Pose2{0.15, 0.0, 0.0}, config.safety),
        view(sensing.update(scan, scan.stamp + age, at_rest(scan.stamp + age))) {}

  static MotionEstimate at_rest(double stamp) {
    MotionEstimate motion;
    motion.stamp = stamp;
    motion.valid = true;
    return motion;
  }

  ObstacleSensing sensing;
  ObstacleView view;
};

TEST(SafetyGuard, LimitsTheCommandToTheBasesAccelerations) {
  const NavigatorConfig config;
  SafetyGuard guard(config);
  const SensedScan nothing_near(config, wall_scan(0.0, 4.9));
  const Command first = guard.command_to_send({0.4, 1.0}, 0.1, nothing_near.view);
  EXPECT_NEAR(first.linear, config.robot.limits.max_linear_acceleration * 0.1, 1e-12);
  EXPECT_NEAR(first.angular, config.robot.limits.max_angular_acceleration * 0.1, 1e-12);
  EXPECT_EQ(guard.last_command().linear, first.linear);
  // A stop is sent as it is: the base brakes as hard as it can.
  const Command stop = guard.command_to_send({}, 0.1, nothing_near.view);
  EXPECT_EQ(stop.linear, 0.0);
  EXPECT_EQ(stop.angular, 0.0);
}

TEST(SafetyGuard, TakesAwayForwardMotionTowardsAWallWithinTheEmergencyTimeAndKeepsTheTurn) {
  const NavigatorConfig config;
  SafetyGuard guard(config);
  // The robot's front is 0.15 + 0.15 − 0.25 = 0.05 m from the wall: 0.5 s at the 0.1 m/s its acceleration
  // allows from rest, within the 0.8 s of the emergency time.
  const SensedScan wall(config, wall_scan(0.0, 0.15));
  for (int tick = 0; tick < 10; ++tick) {
    const Command command = guard.command_to_send({0.4, 0.5}, 0.1, wall.view);
    EXPECT_EQ(command.linear, 0.0) << tick;
    EXPECT_GT(command.angular, 0.0) << tick;
  }
}

// The robot at `odom_T_robot`, at rest, at `stamp`.
MotionEstimate at_rest_at(const Pose2& odom_T_robot, double stamp) {
  MotionEstimate motion = SensedScan::at_rest(stamp);
  motion.odom_T_robot = odom_T_robot;
  return motion;
}

TEST(SafetyGuard, LetsTheRobotBackAwayFromAWallIntoSpaceItHasSeen) {
  const NavigatorConfig config;
  ObstacleSensing sensing(config.laser, Pose2{0.15, 0.0, 0.0}, config.safety);
  const Pose2 facing_back{0.0, 0.0, std::numbers::pi};
  sensing.update(vsnav::navigation::testscans::urg_scan(0.0), 0.0, at_rest_at(facing_back, 0.0));  // free behind
  const ObstacleView wall = sensing.update(wall_scan(1.0, 0.15), 1.0, at_rest_at(Pose2{}, 1.0));
  SafetyGuard guard(config);
  EXPECT_EQ(guard.command_to_send({0.1, 0.0}, 0.1, wall).linear, 0.0);  // into the wall
  EXPECT_LT(guard.command_to_send({-0.1, 0.0}, 0.1, wall).linear, 0.0);  // away from it
}

TEST(SafetyGuard, RefusesBackingUpWhereTheLaserHasNeverLooked) {
  const NavigatorConfig config;
  SafetyGuard guard(config);
  const SensedScan open_space(config, vsnav::navigation::testscans::urg_scan(0.0));  // nothing within 5 m ahead
  EXPECT_EQ(guard.command_to_send({-0.1, 0.2}, 0.1, open_space.view).linear, 0.0);
  EXPECT_GT(guard.command_to_send({0.1, 0.2}, 0.1, open_space.view).linear, 0.0);
}

TEST(SafetyGuard, RefusesBackingUpTowardsAWallSeenOnlyInAnEarlierScan) {
  const NavigatorConfig config;
  ObstacleSensing sensing(config.laser, Pose2{0.15, 0.0, 0.0}, config.safety);
  sensing.update(wall_scan(0.0, 0.15), 0.0, at_rest_at(Pose2{}, 0.0));
  // Turned round on the spot: the wall is 0.05 m behind the robot's back, in the laser's blind sector, and the
  // new scan sees nothing at all.
  const ObstacleView turned =
      sensing.update(vsnav::navigation::testscans::urg_scan(1.0), 1.0, at_rest_at(Pose2{0.0, 0.0, std::numbers::pi}, 1.0));
  ASSERT_EQ(turned.obstacles->size(), 0u);
  SafetyGuard guard(config);
  for (int tick = 0; tick < 5; ++tick) {
    EXPECT_EQ(guard.command_to_send({-0.2, 0.3}, 0.1, turned).linear, 0.0) << tick;
  }
  EXPECT_GT(guard.command_to_send({0.2, 0.0}, 0.1, turned).linear, 0.0);  // away from it is free
  // The same turn with no wall: the space behind was seen free, and the same command goes.
  ObstacleSensing open_sensing(config.laser, Pose2{0.15, 0.0, 0.0}, config.safety);
  open_sensing.update(vsnav::navigation::testscans::urg_scan(0.0), 0.0, at_rest_at(Pose2{}, 0.0));
  const ObstacleView turned_in_the_open = open_sensing.update(vsnav::navigation::testscans::urg_scan(1.0), 1.0,
                                                              at_rest_at(Pose2{0.0, 0.0, std::numbers::pi}, 1.0));
  SafetyGuard free_behind(config);
  EXPECT_LT(free_behind.command_to_send({-0.2, 0.3}, 0.1, turned_in_the_open).linear, 0.0);
}

// The sense stage's view after a scan of a wall `distance` [m] ahead of the laser, the robot then turned round on
// the spot: the wall behind it, in the memory only.
ObstacleView remembered_wall_behind(ObstacleSensing& sensing, double distance) {
  sensing.update(wall_scan(0.0, distance), 0.0, at_rest_at(Pose2{}, 0.0));
  return sensing.update(vsnav::navigation::testscans::urg_scan(1.0), 1.0,
                        at_rest_at(Pose2{0.0, 0.0, std::numbers::pi}, 1.0));
}

TEST(SafetyGuard, KeepsTheMarginToARememberedWallWiderByHalfTheMemoryCellsDiagonal) {
  const NavigatorConfig config;
  // The robot's body 0.15 + 0.22 − 0.25 = 0.12 m from the wall: outside the 0.10 m margin, inside the 0.135 m one
  // of remembered points (0.10 + 0.05 · √2 / 2).
  const SensedScan seen(config, wall_scan(0.0, 0.22));
  SafetyGuard towards_seen(config);
  EXPECT_GT(towards_seen.command_to_send({0.2, 0.0}, 0.1, seen.view).linear, 0.0);
  ObstacleSensing sensing(config.laser, Pose2{0.15, 0.0, 0.0}, config.safety);
  const ObstacleView behind = remembered_wall_behind(sensing, 0.22);
  SafetyGuard towards_remembered(config);
  EXPECT_EQ(towards_remembered.command_to_send({-0.2, 0.0}, 0.1, behind).linear, 0.0);
  // 0.16 m from it, the robot may back towards the remembered wall.
  ObstacleSensing farther_sensing(config.laser, Pose2{0.15, 0.0, 0.0}, config.safety);
  const ObstacleView farther = remembered_wall_behind(farther_sensing, 0.26);
  SafetyGuard towards_farther(config);
  EXPECT_LT(towards_farther.command_to_send({-0.2, 0.0}, 0.1, farther).linear, 0.0);
}

TEST(SafetyGuard, LetsTheRobotDriveTowardsAWallFurtherThanTheEmergencyTime) {
  const NavigatorConfig config;
  SafetyGuard guard(config);
  const SensedScan wall(config, wall_scan(0.0, 1.5));
  Command command;
  for (int tick = 0; tick < 10; ++tick) {
    command = guard.command_to_send({0.4, 0.0}, 0.1, wall.view);
  }
  EXPECT_NEAR(command.linear, 0.4, 1e-12);
}

// A 240° scan, noise-free, of a wall on the robot's left whose nearest point is `distance` [m] from the robot's
// axis, running ahead at `angle` [rad] to the robot's heading (< 0: closing in on the robot's path).
vsnav::laser::LaserScan left_wall_scan(double distance, double angle) {
  vsnav::laser::LaserScan scan = vsnav::navigation::testscans::urg_scan(0.0);
  const Eigen::Vector2d normal(-std::sin(angle), std::cos(angle));  // from the robot's axis towards the wall
  const double offset = distance - normal.dot(Eigen::Vector2d(0.15, 0.0));  // from the laser, 0.15 m ahead
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double along = normal.dot(Eigen::Vector2d(std::cos(scan.beam_angle(i)), std::sin(scan.beam_angle(i))));
    if (along > 1e-3 && offset / along < scan.range_max) {
      scan.ranges[i] = offset / along;
    }
  }
  return scan;
}

TEST(SafetyGuard, SteersAPathGrazingTheMarginAlongItInsteadOfCreepingAlongIt) {
  // The robot 2 cm outside the margin to a wall on its left, heading 8° into it.
  NavigatorConfig creeping;
  creeping.safety.margin.steer_rate = 0.0;
  const SensedScan wall(creeping, left_wall_scan(0.25 + 0.10 + 0.02, -8.0 * std::numbers::pi / 180.0));
  const Command wanted{0.3, 0.0};
  SafetyGuard without(creeping);
  const Command crept = without.command_to_send(wanted, 1.0, wall.view);
  EXPECT_LT(crept.linear, 0.5 * wanted.linear);  // the margin's slowdown: its path meets the margin within 0.5 s
  EXPECT_EQ(crept.angular, 0.0);
  const NavigatorConfig steering;
  SafetyGuard with(steering);
  const Command steered = with.command_to_send(wanted, 1.0, wall.view);
  EXPECT_GT(steered.linear, 0.8 * wanted.linear);
  EXPECT_LT(steered.angular, 0.0);  // away from the wall, on the right
  EXPECT_GE(steered.angular, -steering.safety.margin.steer_rate - 1e-12);
}

TEST(SafetyGuard, DoesNotSteerAPathHeadingStraightIntoAWall) {
  const NavigatorConfig config;
  SafetyGuard guard(config);
  const SensedScan wall(config, wall_scan(0.0, 0.4));  // the front 0.3 m from the wall, 0.2 m outside the margin
  const Command command = guard.command_to_send({0.3, 0.0}, 1.0, wall.view);
  EXPECT_LT(command.linear, 0.15);
  EXPECT_EQ(command.angular, 0.0);  // no turn within steer_rate gets much farther
}

// A 240° scan, noise-free, of a person (a circle of radius 0.25 m) centred at `centre` [m] in the laser's frame.
vsnav::laser::LaserScan person_scan(double stamp, const Eigen::Vector2d& centre) {
  vsnav::laser::LaserScan scan = vsnav::navigation::testscans::urg_scan(stamp);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const Eigen::Vector2d u(std::cos(scan.beam_angle(i)), std::sin(scan.beam_angle(i)));
    const double along = centre.dot(u);
    const double miss2 = centre.squaredNorm() - along * along;
    if (along > 0.0 && miss2 < 0.25 * 0.25) {
      scan.ranges[i] = along - std::sqrt(0.25 * 0.25 - miss2);
    }
  }
  return scan;
}

// The sense stage's view of the robot at rest at the origin after six scans 0.1 s apart of a person at
// `person(t)` (laser frame), with tracking or without.
ObstacleView view_of_person(ObstacleSensing& sensing, const std::function<Eigen::Vector2d(double)>& person) {
  ObstacleView view;
  for (int k = 0; k <= 5; ++k) {
    const double t = 0.1 * k;
    view = sensing.update(person_scan(t, person(t)), t, SensedScan::at_rest(t));
  }
  return view;
}

ObstacleSensing sensing_for(const NavigatorConfig& config) {
  return ObstacleSensing(config.laser, Pose2{0.15, 0.0, 0.0}, config.safety,
                         config.tracking.enabled ? std::optional(config.tracking.tracker) : std::nullopt);
}

TEST(SafetyGuard, WithTrackingStopsForAPersonWalkingAtItThatAStaticViewWouldDriveTowards) {
  for (const bool tracking : {false, true}) {
    SCOPED_TRACE(tracking);
    NavigatorConfig config;
    config.tracking.enabled = tracking;
    ObstacleSensing sensing = sensing_for(config);
    // Coming at 1.2 m/s: at 0.5 s its front is 0.95 m from the robot's, 0.73 s away at the closing speed (1.2 m/s
    // and the 0.1 m/s the robot's acceleration allows from rest), within the 0.8 s of the emergency time.
    const ObstacleView view = view_of_person(sensing, [](double t) { return Eigen::Vector2d(1.9 - 1.2 * t, 0.0); });
    SafetyGuard guard(config);
    EXPECT_EQ(guard.command_to_send({0.3, 0.0}, 0.1, view).linear, tracking ? 0.0 : 0.1);
    // What the tick reports of it: one moving track, where it is and coming at its speed.
    const auto tracks = view.tracks_in_robot_frame(Pose2{});
    ASSERT_EQ(tracks.size(), tracking ? 1u : 0u);
    if (tracking) {
      EXPECT_TRUE(tracks[0].moving);
      EXPECT_LT((tracks[0].position - Eigen::Vector2d(0.15 + 1.3, 0.0)).norm(), 0.1);
      EXPECT_LT((tracks[0].velocity - Eigen::Vector2d(-1.2, 0.0)).norm(), 0.3);
    }
  }
}

TEST(SafetyGuard, WithTrackingYieldsToAPersonAboutToCrossItsWayAndNotToOneWalkingAway) {
  NavigatorConfig config;
  config.tracking.enabled = true;
  // The robot at 0.3 m/s; a person crossing 0.9 m ahead of it at 0.9 m/s, 1.2 m to its right now: they would
  // meet within the margin in about 1.1 s, between the emergency time (0.8 s) and the yield time (2.5 s).
  const auto crossing = [](double t) { return Eigen::Vector2d(0.75, -1.65 + 0.9 * t); };
  const auto leaving = [](double t) { return Eigen::Vector2d(0.75, 1.6 + 0.9 * t); };
  for (const bool coming : {true, false}) {
    SCOPED_TRACE(coming);
    ObstacleSensing sensing = sensing_for(config);
    const ObstacleView view = view_of_person(sensing, coming ? std::function(crossing) : std::function(leaving));
    SafetyGuard guard(config);
    const SensedScan nothing_near(config, wall_scan(0.0, 4.9));
    for (int tick = 0; tick < 3; ++tick) {
      guard.command_to_send({0.3, 0.0}, 0.1, nothing_near.view);  // up to speed
    }
    const double linear = guard.command_to_send({0.3, 0.0}, 0.1, view).linear;
    if (coming) {
      EXPECT_GT(linear, 0.0);
      EXPECT_LT(linear, 0.25);
    } else {
      EXPECT_DOUBLE_EQ(linear, 0.3);
    }
  }
}

TEST(SafetyGuard, WithTrackingStepsTheStandingRobotOutOfTheWayOfAPersonWalkingAtIt) {
  NavigatorConfig config;
  config.tracking.enabled = true;
  // Coming at 1 m/s, 0.15 m to the left of the robot's centre line: it would walk into the robot standing.
  const auto coming = [](double t) { return Eigen::Vector2d(2.9 - 1.0 * t, 0.15); };
  ObstacleSensing sensing = sensing_for(config);
  const ObstacleView view = view_of_person(sensing, coming);
  SafetyGuard guard(config);
  Command sent;
  for (int tick = 0; tick < 5; ++tick) {
    sent = guard.command_to_send({0.0, 0.0}, 0.1, view);  // the behaviour wants it to stand
  }
  EXPECT_TRUE(guard.yielded());
  EXPECT_NE(sent.linear, 0.0);
  // The way it goes keeps it farther from the person than standing would.
  const WalkerEvasion evasion(config);
  vsnav::laser::PointGroups person;
  person.add_group(view.obstacles->clusters()[0]);
  vsnav::laser::PointGroups still;
  const std::vector<Eigen::Vector2d> velocity{view.velocities[0]};
  ASSERT_FALSE(velocity[0].isZero());
  const SeparatedObstacles obstacles{still, person, velocity};
  EXPECT_GT(evasion.least_clearance_to_moving(sent, sent, view.scan_T_robot, obstacles),
            evasion.least_clearance_to_moving({0.0, 0.0}, {0.0, 0.0}, view.scan_T_robot, obstacles) + 0.05);
}

TEST(SafetyGuard, WithTrackingLetsAStandingRobotStandWhenThePersonPassesClear) {
  NavigatorConfig config;
  config.tracking.enabled = true;
  const auto passing = [](double t) { return Eigen::Vector2d(2.9 - 1.0 * t, 1.2); };  // 1.2 m to its left
  ObstacleSensing sensing = sensing_for(config);
  const ObstacleView view = view_of_person(sensing, passing);
  SafetyGuard guard(config);
  const Command sent = guard.command_to_send({0.0, 0.0}, 0.1, view);
  EXPECT_EQ(sent.linear, 0.0);
  EXPECT_EQ(sent.angular, 0.0);
  EXPECT_FALSE(guard.yielded());
}

TEST(SafetyGuard, DoesNotJudgeAStaleLaser) {
  // Nothing is known of a stale laser's surroundings: the behaviour machine holds the robot in safe-stop, and the
  // guard does not stop a command on data that old.
  const NavigatorConfig config;
  SafetyGuard guard(config);
  const SensedScan stale(config, wall_scan(0.0, 0.15), 1.0);
  ASSERT_FALSE(stale.view.laser.ok);
  EXPECT_GT(guard.command_to_send({0.4, 0.0}, 0.1, stale.view).linear, 0.0);
}

TEST(SafetyGuard, IsOffWithTheAvoidance) {
  NavigatorConfig config;
  config.avoidance.enabled = false;
  SafetyGuard guard(config);
  const SensedScan wall(config, wall_scan(0.0, 0.15));
  EXPECT_GT(guard.command_to_send({0.4, 0.0}, 0.1, wall.view).linear, 0.0);
}

}  // namespace
