// The laser's obstacle tracking (issue #23) on simulated scans through the whole obstacle pipeline: people
// walking past a robot that drives, against the simulator's ground truth.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "vsnav/experiments/mission.hpp"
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

// What the tracker made of the walkers' room: the velocity errors of the tracks nearest each person within 4 m
// (within 0.3 m of it, confirmed), of how many samples, how many of those tracks were moving while their person
// walked, and how many times a track on the box was moving.
struct TrackingRun {
  std::vector<double> errors;
  int samples = 0;
  int walking = 0;         // samples of a tracked person walking faster than the moving speed
  int walking_moving = 0;  // … whose track was moving
  int box_moving = 0;
};

// 10 s, one scan a step, the robot at 0.15 m/s turning gently; `with_scans`: the tracker also has each scan.
TrackingRun track_the_walkers_room(bool with_scans) {
  const vsnav::sim::Scenario scenario = walkers_room();
  vsnav::sim::Simulation simulation(scenario, 1);
  const vsnav::geometry::Pose2 robot_T_laser = scenario.sensors.laser.mount.robot_T_sensor();
  vsnav::laser::ObstacleModel model({}, robot_T_laser);
  vsnav::laser::ObstacleTracker tracker;
  TrackingRun run;
  for (int k = 0; k < 100; ++k) {
    const auto truth = simulation.ground_truth();  // the pose at the scan, which fires first in the step
    const auto readings = simulation.step({0.15, 0.05 * std::sin(0.3 * k)}, 0.1);
    const vsnav::laser::LaserScan scan = vsnav::experiments::to_laser_scan(*readings.scan);
    model.update(scan);
    if (with_scans) {
      tracker.update(scan.stamp, model.clusters(), model.viewpoint(), truth.world_T_robot, scan, robot_T_laser);
    } else {
      tracker.update(scan.stamp, model.clusters(), model.viewpoint(), truth.world_T_robot);
    }
    for (const auto& track : tracker.tracks()) {
      if ((track.filter.position() - Eigen::Vector2d(5.0, -1.8)).norm() < 0.5 && track.moving) {
        ++run.box_moving;
      }
    }
    for (const vsnav::sim::Walker& walker : scenario.world.people) {
      const vsnav::sim::WalkerState state = vsnav::sim::walker_state(walker, scan.stamp);
      if ((state.position - truth.world_T_robot.translation()).norm() > 4.0 || scan.stamp < 1.0) {
        continue;
      }
      ++run.samples;
      const auto nearest = std::min_element(tracker.tracks().begin(), tracker.tracks().end(), [&](auto& a, auto& b) {
        return (a.filter.position() - state.position).norm() < (b.filter.position() - state.position).norm();
      });
      if (nearest != tracker.tracks().end() && nearest->confirmed &&
          (nearest->filter.position() - state.position).norm() < 0.3) {
        run.errors.push_back((nearest->filter.velocity() - state.velocity).norm());
        if (state.velocity.norm() > 0.3) {
          ++run.walking;
          run.walking_moving += nearest->moving ? 1 : 0;
        }
      }
    }
  }
  return run;
}

double median(std::vector<double> values) {
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

TEST(WalkerTracking, VelocitiesOfPeopleWithinFourMetresAreWithinATenthOfAMetrePerSecondAndTheBoxStaysStatic) {
  const TrackingRun run = track_the_walkers_room(false);
  ASSERT_GT(run.samples, 100);
  // Tracked most of the time they are in view (a person behind another, or behind the robot, is not).
  EXPECT_GT(static_cast<double>(run.errors.size()) / run.samples, 0.7);
  EXPECT_LT(median(run.errors), 0.1);
  EXPECT_EQ(run.box_moving, 0);
}

TEST(WalkerTracking, WithTheScansThePeopleWalkingAreMovingAndTheBoxNever) {
  // The free-space test: a person's returns go through space a scan 0.3 s before saw free, the box's do not.
  const TrackingRun run = track_the_walkers_room(true);
  ASSERT_GT(run.samples, 100);
  EXPECT_GT(static_cast<double>(run.errors.size()) / run.samples, 0.7);
  EXPECT_LT(median(run.errors), 0.1);
  ASSERT_GT(run.walking, 50);
  EXPECT_GT(static_cast<double>(run.walking_moving) / run.walking, 0.7);
  EXPECT_EQ(run.box_moving, 0);
}

TEST(WalkerTracking, APersonWalkingIntoTheBlindSectorIsPredictedThereForCoastUnseenThenRetired) {
  // The robot stands facing +x; a person passes on its left at 1 m/s and walks on behind it, out of the 240° sweep
  // once past x ≈ −0.7 (t ≈ 2.2 s).
  const vsnav::sim::Scenario scenario = vsnav::sim::parse_scenario(R"(
name: blind_sector
world:
  walls: [[[-6, -4], [6, -4], [6, 4], [-6, 4], [-6, -4]]]
  posters: [{id: goal, image: procedural:7, center: [6.0, 0.0, 1.25], facing_deg: 180}]
  people: [{radius: 0.25, speed: 1.0, path: [[1.5, 1.2], [-4.5, 1.2]]}]
robot: {start: {x: 0.0, y: 0.0, heading_deg: 0}}
mission: {landmark: goal, goal: {x: 4.0, y: 0.0, heading_deg: 0}}
)",
                                                                   ".");
  vsnav::sim::Simulation simulation(scenario, 1);
  const vsnav::geometry::Pose2 robot_T_laser = scenario.sensors.laser.mount.robot_T_sensor();
  vsnav::laser::ObstacleModel model({}, robot_T_laser);
  const vsnav::laser::TrackingParams params;
  vsnav::laser::ObstacleTracker tracker(params);
  std::optional<double> lost;  // when the last association was
  bool coasted_near_the_person = false;
  for (int k = 0; k < 60; ++k) {
    const auto readings = simulation.step({0.0, 0.0}, 0.1);
    const vsnav::laser::LaserScan scan = vsnav::experiments::to_laser_scan(*readings.scan);
    model.update(scan);
    tracker.update(scan.stamp, model.clusters(), model.viewpoint(), vsnav::geometry::Pose2{}, scan, robot_T_laser);
    const auto moving = std::find_if(tracker.tracks().begin(), tracker.tracks().end(),
                                     [](const vsnav::laser::Track& t) { return t.moving; });
    if (moving == tracker.tracks().end()) {
      continue;
    }
    if (moving->last_seen < scan.stamp) {
      lost = lost.value_or(moving->last_seen);
      const Eigen::Vector2d truth = vsnav::sim::walker_state(scenario.world.people[0], scan.stamp).position;
      if (scan.stamp - *lost > params.retire_after) {
        coasted_near_the_person |= (moving->filter.position() - truth).norm() < 0.5;
      }
    }
    EXPECT_LE(scan.stamp - moving->last_seen, params.coast_unseen + 1e-9) << "retired after coast_unseen";
  }
  ASSERT_TRUE(lost.has_value());
  EXPECT_TRUE(coasted_near_the_person);
}

}  // namespace
