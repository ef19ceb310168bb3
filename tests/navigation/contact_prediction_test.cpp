#include "vsnav/navigation/contact_prediction.hpp"

#include <gtest/gtest.h>

#include <initializer_list>
#include <optional>
#include <utility>

#include "vsnav/geometry/angle.hpp"
#include "vsnav/navigation/navigator_config.hpp"
#include "vsnav/sim/laser_simulator.hpp"
#include "vsnav/sim/world.hpp"
#include "test_scans.hpp"

namespace {

using vsnav::geometry::Pose2;
using vsnav::laser::ControlFunction;
using vsnav::laser::Footprint;
using vsnav::laser::PointGroups;
using vsnav::laser::PredictedContact;
using vsnav::navigation::MotionEstimate;
using vsnav::navigation::NavigatorConfig;
using vsnav::navigation::ObstacleSensing;
using vsnav::navigation::ObstacleView;
using vsnav::navigation::predict_contact;

const Pose2 kRobotTLaser{0.15, 0.0, 0.0};

// A wall whose face y = 0.5 runs from x = −2 to 2, on the robot's left.
vsnav::sim::World wall_on_the_left() {
  vsnav::sim::World world;
  world.obstacles.push_back(vsnav::sim::BoxObstacle{Eigen::Vector2d(0.0, 0.55), Eigen::Vector2d(4.0, 0.1), 0.0, 1.0});
  return world;
}

// The sense stage after a scan from each of `poses`, 0.1 s apart, the odometry exact and the scans without noise.
struct Sensing {
  explicit Sensing(vsnav::sim::World scene) : world(std::move(scene)), laser(world, vsnav::sim::LaserConfig{}),
                                               sensing(config.laser, kRobotTLaser, config.safety) {}

  ObstacleView sense(std::initializer_list<Pose2> poses) {
    ObstacleView view;
    double stamp = 0.0;
    for (const Pose2& world_T_robot : poses) {
      const vsnav::laser::LaserScan scan =
          vsnav::navigation::testscans::simulated_scan(laser, world_T_robot * kRobotTLaser, stamp);
      MotionEstimate motion;
      motion.stamp = stamp;
      motion.odom_T_robot = world_T_robot;
      motion.valid = true;
      view = sensing.update(scan, stamp, motion);
      stamp += 0.1;
    }
    return view;
  }

  NavigatorConfig config;
  vsnav::sim::World world;
  vsnav::sim::LaserRayCaster laser;
  ObstacleSensing sensing;
};

const Footprint kFootprint = Footprint::disk(0.3);

// Backing up and turning right: the robot's rear swings towards the wall behind its left side.
const ControlFunction kBackLeftwards = [](const Pose2&, double) { return vsnav::geometry::UnicycleVelocity{-0.2, -0.6}; };

TEST(ContactPrediction, BackingTowardsAWallPassedAndOutOfViewNowTouchesItsRememberedPoints) {
  Sensing sensing(wall_on_the_left());
  // Seen from 1 m back along it, then from here: the wall behind the laser's 240° is remembered only.
  const ObstacleView view = sensing.sense({{-1.0, 0.0, 0.0}, {0.0, 0.0, 0.0}});
  ASSERT_NE(view.remembered, nullptr);
  ASSERT_FALSE(view.remembered->empty());
  PointGroups buffer;
  const std::optional<PredictedContact> with_memory =
      predict_contact(view, kBackLeftwards, kFootprint, sensing.config.safety.prediction, buffer);
  const std::optional<PredictedContact> scan_alone = vsnav::laser::predict_collision(
      view.scan_T_robot, kBackLeftwards, kFootprint, view.obstacles->clusters(), sensing.config.safety.prediction);
  ASSERT_TRUE(with_memory.has_value());
  EXPECT_EQ(with_memory->obstacle, 0u);  // the wall's cluster, seen now ahead of the robot
  EXPECT_NEAR(with_memory->point.y(), 0.5, 0.01);
  EXPECT_LT(with_memory->point.x(), -0.15);  // behind the scan's view, which ends at x = −0.14
  // The scan alone sees the contact 0.34 s later, 0.2 m further on, where its view of the wall begins.
  ASSERT_TRUE(scan_alone.has_value());
  EXPECT_LT(with_memory->time, scan_alone->time - 0.2);
}

TEST(ContactPrediction, TheReacquisitionArcSlowsDownInProportionToItsTimeToContact) {
  Sensing sensing(wall_on_the_left());
  const ObstacleView view = sensing.sense({{0.0, 0.0, 0.0}});
  PointGroups buffer;
  const auto reacquire = [&](double linear, double angular) {
    return vsnav::navigation::reacquisition_command({.linear = linear, .angular = angular}, view, kFootprint,
                                                    sensing.config.safety.prediction, buffer);
  };
  // Curving left onto the wall 0.5 m away: the disk of 0.3 m touches it after about 0.4 m of the arc.
  const ControlFunction arc = [](const Pose2&, double) { return vsnav::geometry::UnicycleVelocity{0.2, 0.5}; };
  const std::optional<PredictedContact> contact =
      predict_contact(view, arc, kFootprint, sensing.config.safety.prediction, buffer);
  ASSERT_TRUE(contact.has_value());
  ASSERT_GT(contact->time, 0.5);
  ASSERT_LT(contact->time, 3.0);
  const vsnav::navigation::Command into_the_wall = reacquire(0.2, 0.5);
  EXPECT_NEAR(into_the_wall.linear, 0.2 * contact->time / sensing.config.safety.prediction.horizon, 1e-12);
  EXPECT_EQ(into_the_wall.angular, 0.5);
  // Touching now (the wall 0.3 m away on the left): on the spot, as in the thesis.
  Sensing beside(wall_on_the_left());
  const ObstacleView against = beside.sense({{0.0, 0.2, 0.0}});
  const vsnav::navigation::Command on_the_spot = vsnav::navigation::reacquisition_command(
      {.linear = 0.2, .angular = 0.5}, against, kFootprint, sensing.config.safety.prediction, buffer);
  EXPECT_NEAR(on_the_spot.linear, 0.0, 0.02);
  const vsnav::navigation::Command away = reacquire(0.2, -0.5);
  EXPECT_EQ(away.linear, 0.2);
  EXPECT_EQ(away.angular, -0.5);
  EXPECT_EQ(reacquire(0.0, 0.5).angular, 0.5);  // on the spot already
}

TEST(ContactPrediction, AnObstacleOutOfViewEntirelyIsLeftToTheGuard) {
  vsnav::sim::World world;  // a bin 0.6 m wide, faced, then behind the robot
  world.obstacles.push_back(vsnav::sim::BoxObstacle{Eigen::Vector2d(0.0, 0.8), Eigen::Vector2d(0.6, 0.6), 0.0, 1.0});
  Sensing sensing(world);
  const ObstacleView view = sensing.sense({{0.0, 0.0, vsnav::geometry::pi / 2}, {0.0, 0.0, -vsnav::geometry::pi / 2}});
  ASSERT_EQ(view.obstacles->size(), 0u);
  ASSERT_FALSE(view.remembered->empty());
  PointGroups buffer;
  const ControlFunction back = [](const Pose2&, double) { return vsnav::geometry::UnicycleVelocity{-0.2, 0.0}; };
  // No cluster of the scan to go round: no dangerous obstacle (the guard stops the robot short of the bin).
  EXPECT_FALSE(predict_contact(view, back, kFootprint, sensing.config.safety.prediction, buffer).has_value());
}

}  // namespace
