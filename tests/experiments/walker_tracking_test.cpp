// The laser's obstacle tracking (issue #23) on simulated scans through the whole obstacle pipeline: people
// walking past a robot that drives, against the simulator's ground truth.

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "vsnav/laser/obstacle_model.hpp"
#include "vsnav/laser/obstacle_tracker.hpp"
#include "vsnav/sim/scenario.hpp"
#include "vsnav/sim/simulation.hpp"

namespace {

// A room with a box; one person crossing ahead of the robot, one coming towards it and turning off, one pausing.
vsnav::sim::Scenario walkers_room() {
  return vsnav::sim::parse_scenario(R"(
name: walker_tracking
world:
  walls: [[[-1, -4], [10, -4], [10, 4], [-1, 4], [-1, -4]]]
  posters: [{id: goal, image: procedural:7, center: [10.0, 0.0, 1.25], facing_deg: 180}]
  obstacles:
    - box: {center: [5.0, -1.8], size: [0.5, 0.5], yaw_deg: 20, height: 0.9}
  people:
    - {radius: 0.25, speed: 1.1, start_s: 1.0, path: [[3.0, -3.0], [3.0, 3.0]]}
    - {radius: 0.3, speed: 0.8, start_s: 0.0, path: [[7.5, 0.6], [2.5, 0.6], [2.5, 3.0]]}
    - {radius: 0.2, speed: 0.6, start_s: 2.0, path: [[6.0, 3.0], [6.0, 1.5], [7.5, 1.5]], pause_s: [0, 2, 0]}
robot: {start: {x: 0.0, y: 0.0, heading_deg: 0}}
mission: {landmark: goal, goal: {x: 7.8, y: 0.0, heading_deg: 0}}
)",
                                    ".");
}

TEST(WalkerTracking, VelocitiesOfPeopleWithinFourMetresAreWithinATenthOfAMetrePerSecondAndTheBoxStaysStatic) {
  const vsnav::sim::Scenario scenario = walkers_room();
  vsnav::sim::Simulation simulation(scenario, 1);
  vsnav::laser::ObstacleModel model({}, scenario.sensors.laser.mount.robot_T_sensor());
  vsnav::laser::ObstacleTracker tracker;
  std::vector<double> errors;
  int samples = 0;
  for (int k = 0; k < 100; ++k) {  // 10 s, one scan a step, the robot at 0.15 m/s turning gently
    const auto truth = simulation.ground_truth();  // the pose at the scan, which fires first in the step
    const auto readings = simulation.step({0.15, 0.05 * std::sin(0.3 * k)}, 0.1);
    ASSERT_TRUE(readings.scan.has_value());
    vsnav::laser::LaserScan scan;
    scan.stamp = readings.scan->stamp;
    scan.angle_min = readings.scan->angle_min;
    scan.angle_increment = readings.scan->angle_increment;
    scan.range_min = readings.scan->range_min;
    scan.range_max = readings.scan->range_max;
    scan.ranges.assign(readings.scan->ranges.begin(), readings.scan->ranges.end());
    model.update(scan);
    tracker.update(scan.stamp, model.clusters(), model.viewpoint(), truth.world_T_robot);
    for (const auto& track : tracker.tracks()) {
      if ((track.filter.position() - Eigen::Vector2d(5.0, -1.8)).norm() < 0.5) {
        EXPECT_FALSE(track.moving) << "the box, at t = " << scan.stamp;
      }
    }
    for (const vsnav::sim::Walker& walker : scenario.world.people) {
      const vsnav::sim::WalkerState state = vsnav::sim::walker_state(walker, scan.stamp);
      if ((state.position - truth.world_T_robot.translation()).norm() > 4.0 || scan.stamp < 1.0) {
        continue;
      }
      ++samples;
      const auto nearest = std::min_element(tracker.tracks().begin(), tracker.tracks().end(), [&](auto& a, auto& b) {
        return (a.filter.position() - state.position).norm() < (b.filter.position() - state.position).norm();
      });
      if (nearest != tracker.tracks().end() && nearest->confirmed &&
          (nearest->filter.position() - state.position).norm() < 0.3) {
        errors.push_back((nearest->filter.velocity() - state.velocity).norm());
      }
    }
  }
  ASSERT_GT(samples, 100);
  // Tracked most of the time they are in view (a person behind another, or behind the robot, is not).
  EXPECT_GT(static_cast<double>(errors.size()) / samples, 0.7);
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  EXPECT_LT(errors[errors.size() / 2], 0.1);
}

}  // namespace
