// The simulator's walking people (issue #23): seen by the laser and the camera where they are at each reading's
// time, occluding the poster, colliding with the robot, kept out of reference images.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <opencv2/core.hpp>

#include "vsnav/error.hpp"
#include "vsnav/sim/scenario.hpp"
#include "vsnav/sim/simulation.hpp"

namespace {

using vsnav::geometry::Pose2;
using vsnav::sim::Scenario;
using vsnav::sim::Simulation;

// A room with the poster straight ahead of the robot at 9 m; a person crosses the robot's line of sight 3 m ahead,
// from y = −2 to y = 2 at 1 m/s from t = 1 s (on the line at t = 3 s).
Scenario crossing(const std::string& people) {
  return vsnav::sim::parse_scenario(R"(
name: walking_people_test
world:
  walls: [[[-1, -3], [9, -3], [9, 3], [-1, 3], [-1, -3]]]
  posters: [{id: goal, image: procedural:7, center: [9.0, 0.0, 1.25], facing_deg: 180}]
  people: )" + people + R"(
robot: {start: {x: 0.0, y: 0.0, heading_deg: 0}}
mission: {landmark: goal, goal: {x: 6.8, y: 0.0, heading_deg: 0}}
)",
                                    ".");
}

const std::string kCrossing = "[{radius: 0.25, speed: 1.0, start_s: 1.0, path: [[3.1, -2.0], [3.1, 2.0]]}]";

// [m] the range the middle beam (straight ahead) reads.
double range_ahead(const vsnav::sim::SimulatedScan& scan) {
  const int middle = static_cast<int>(std::lround(-scan.angle_min / scan.angle_increment));
  return scan.ranges[middle];
}

// [m] the shortest range any beam reads.
double nearest_return(const vsnav::sim::SimulatedScan& scan) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const float range : scan.ranges) {
    if (std::isfinite(range)) {
      nearest = std::min<double>(nearest, range);
    }
  }
  return nearest;
}

TEST(WalkingPeople, TheLaserSeesAPersonCrossingAheadWhereItIsAtTheScansTime) {
  Simulation simulation(crossing(kCrossing), 1);
  const double laser_x = simulation.scenario().sensors.laser.mount.x;
  int scans_on_the_person = 0;
  for (int k = 0; k < 150; ++k) {  // 5 s, standing
    const auto readings = simulation.step({0.0, 0.0}, 1.0 / 30.0);
    if (!readings.scan) {
      continue;
    }
    const double t = readings.scan->stamp;
    const double y = -2.0 + std::max(0.0, t - 1.0);  // the person's centre
    const double ahead = range_ahead(*readings.scan);
    if (std::abs(y) < 0.1) {
      // Its front, 3.1 − 0.25 m from the robot's centre (range noise 1 cm by default).
      EXPECT_NEAR(ahead, 3.1 - laser_x - std::sqrt(0.25 * 0.25 - y * y), 0.05) << "t = " << t;
      ++scans_on_the_person;
    } else if (std::abs(y) > 0.4) {
      EXPECT_FALSE(ahead < 5.0) << "t = " << t;  // the wall behind, beyond the laser's 5 m
    }
  }
  EXPECT_GE(scans_on_the_person, 1);
}

TEST(WalkingPeople, APersonPassingInFrontOfThePosterHidesItFromTheCameraAndTheTruthSaysSo) {
  Simulation simulation(crossing(kCrossing), 1);
  const cv::Mat reference = simulation.render_view(simulation.scenario().robot.start);
  bool hidden_once = false;
  for (int k = 0; k < 150; ++k) {
    const auto readings = simulation.step({0.0, 0.0}, 1.0 / 30.0);
    const double y = -2.0 + std::max(0.0, simulation.time() - 1.0);
    const bool in_front = std::abs(y) < 0.2;  // the poster's half width (0.28 m) is 0.1 m at the person's depth
    if (in_front) {
      EXPECT_FALSE(simulation.ground_truth().landmark_fully_visible) << "t = " << simulation.time();
    }
    if (in_front && readings.image) {
      // The person covers the middle of the image, where the poster is in the reference.
      const cv::Rect middle(300, 200, 40, 80);
      EXPECT_GT(cv::norm((*readings.image)(middle), reference(middle), cv::NORM_L1) / middle.area(), 10.0);
      hidden_once = true;
    }
    if (std::abs(y) > 1.5) {
      EXPECT_TRUE(simulation.ground_truth().landmark_fully_visible) << "t = " << simulation.time();
    }
  }
  EXPECT_TRUE(hidden_once);
}

TEST(WalkingPeople, AReferenceImageIsTakenWithNobodyWalkingAbout) {
  Scenario with_person = crossing("[{radius: 0.3, speed: 1.0, path: [[2.0, 0.0]]}]");  // standing in the way
  Scenario without = with_person;
  without.world.people.clear();
  const Pose2 start = with_person.robot.start;
  const cv::Mat with_view = Simulation(with_person, 1).render_view(start);
  EXPECT_EQ(cv::norm(with_view, Simulation(without, 1).render_view(start), cv::NORM_INF), 0.0);
}

TEST(WalkingPeople, APersonWalkingIntoTheStandingRobotIsACollision) {
  Simulation simulation(crossing("[{radius: 0.25, speed: 1.0, path: [[1.5, 0.0], [0.0, 0.0]]}]"), 1);
  double touched_at = -1.0;
  for (int k = 0; k < 60 && touched_at < 0.0; ++k) {
    simulation.step({0.0, 0.0}, 1.0 / 30.0);
    if (simulation.ground_truth().collided) {
      touched_at = simulation.time();
    }
  }
  // The bodies touch when the person's centre is radius + robot radius from the robot's: 1.5 − 0.5 m walked.
  const double contact = 1.5 - (0.25 + simulation.scenario().robot.radius);
  EXPECT_NEAR(touched_at, contact, 1.0 / 30.0 + 1e-9);
  EXPECT_NEAR(simulation.ground_truth().world_T_robot.x, 0.0, 1e-12);
  const auto& first = simulation.ground_truth().contact;
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->person, std::optional<std::size_t>(0));
  EXPECT_EQ(first->approach_speed, 0.0);  // it stood
}

TEST(WalkingPeople, AnAttentivePersonStopsShortOfTheStandingRobotAndTheTruthShowsItStanding) {
  Simulation simulation(crossing("[{radius: 0.25, speed: 1.0, attentive: true, path: [[1.5, 0.0], [0.0, 0.0]]}]"), 1);
  for (int k = 0; k < 90; ++k) {
    simulation.step({0.0, 0.0}, 1.0 / 30.0);
  }
  EXPECT_FALSE(simulation.ground_truth().collided);
  EXPECT_GT(simulation.ground_truth().clearance, 0.25);
  EXPECT_EQ(simulation.ground_truth().walkers[0].velocity.norm(), 0.0);
}

TEST(WalkingPeople, TheRobotCannotDriveThroughAStandingPerson) {
  Simulation simulation(crossing("[{radius: 0.25, speed: 1.0, path: [[1.5, 0.0]]}]"), 1);
  for (int k = 0; k < 150; ++k) {
    simulation.step({0.4, 0.0}, 1.0 / 30.0);
  }
  const auto truth = simulation.ground_truth();
  EXPECT_TRUE(truth.collided);
  EXPECT_GT(truth.clearance, -1e-9);
  EXPECT_LT(truth.world_T_robot.x, 1.5 - 0.25 - simulation.scenario().robot.radius);
  ASSERT_TRUE(truth.contact.has_value());
  EXPECT_EQ(truth.contact->person, std::optional<std::size_t>(0));
  EXPECT_NEAR(truth.contact->approach_speed, 0.4, 1e-9);  // the robot's top speed, straight at it
}

TEST(WalkingPeople, TheTruthGivesEachPersonsPositionAndVelocity) {
  Simulation simulation(crossing(kCrossing), 1);
  for (int k = 0; k < 60; ++k) {
    simulation.step({0.0, 0.0}, 1.0 / 30.0);
  }
  const auto truth = simulation.ground_truth();
  ASSERT_EQ(truth.walkers.size(), 1u);
  EXPECT_NEAR((truth.walkers[0].position - Eigen::Vector2d(3.1, -1.0)).norm(), 0.0, 1e-9);  // t = 2 s
  EXPECT_NEAR((truth.walkers[0].velocity - Eigen::Vector2d(0.0, 1.0)).norm(), 0.0, 1e-12);
}

TEST(WalkingPeople, SameSeedGivesTheSameScans) {
  Simulation first(crossing(kCrossing), 3);
  Simulation second(crossing(kCrossing), 3);
  for (int k = 0; k < 120; ++k) {
    const auto a = first.step({0.2, 0.1}, 1.0 / 30.0);
    const auto b = second.step({0.2, 0.1}, 1.0 / 30.0);
    ASSERT_EQ(a.scan.has_value(), b.scan.has_value());
    if (a.scan) {
      ASSERT_EQ(a.scan->ranges, b.scan->ranges) << "step " << k;
      EXPECT_LT(nearest_return(*a.scan), 9.0);
    }
  }
}

}  // namespace
