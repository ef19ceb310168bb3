#include "vsnav/sim/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "vsnav/geometry/angle.hpp"
#include "vsnav/sim/ground_truth.hpp"

namespace {

using vsnav::geometry::Pose2;
using vsnav::sim::Simulation;

vsnav::sim::Scenario scenario(bool stereo) {
  return vsnav::sim::parse_scenario(std::string(R"(
name: simulation_test
world:
  walls: [[[-1, -3], [9, -3], [9, 3], [-1, 3], [-1, -3]]]
  posters: [{id: goal, image: procedural:7, center: [9.0, 0.0, 1.25], facing_deg: 180}]
  obstacles:
    - box: {center: [4.5, 0.1], size: [0.6, 1.0], yaw_deg: 0, height: 0.6}
    - cylinder: {center: [2.0, -1.5], radius: 0.25, height: 1.0}
robot: {start: {x: 0.0, y: 0.0, heading_deg: 5}}
mission: {landmark: goal, goal: {x: 6.8, y: 0.0, heading_deg: 0}}
)") + (stereo ? "sensors: {stereo: {baseline: 0.12}}\n" : ""),
                                    ".");
}

TEST(Simulation, SensorsFireAtTheirRates) {
  Simulation simulation(scenario(false), 1);
  int images = 0, scans = 0, odometry = 0;
  for (int k = 0; k < 100; ++k) {  // 2 s in steps of 20 ms
    const auto readings = simulation.step({0.2, 0.1}, 0.02);
    images += readings.image ? 1 : 0;
    scans += readings.scan ? 1 : 0;
    odometry += readings.odometry ? 1 : 0;
  }
  // Each sensor fires at t = 0 and then once per period: 15 Hz, 10 Hz and 50 Hz over [0, 2] s.
  EXPECT_EQ(images, 31);
  EXPECT_EQ(scans, 21);
  // 101 readings at 50 Hz; the first step holds two (at 0 and 0.02 s) and returns the later one.
  EXPECT_EQ(odometry, 100);
  EXPECT_NEAR(simulation.time(), 2.0, 1e-9);
}

TEST(Simulation, SameSeedGivesBitIdenticalImagesScansAndOdometry) {
  Simulation first(scenario(true), 5);
  Simulation second(scenario(true), 5);
  for (int k = 0; k < 30; ++k) {
    const vsnav::geometry::UnicycleVelocity command{0.3, 0.4 * std::sin(0.2 * k)};
    const auto a = first.step(command, 1.0 / 30.0);
    const auto b = second.step(command, 1.0 / 30.0);
    ASSERT_EQ(a.image.has_value(), b.image.has_value());
    if (a.image) {
      ASSERT_EQ(cv::norm(*a.image, *b.image, cv::NORM_INF), 0.0) << "step " << k;
      ASSERT_EQ(cv::norm(*a.right_image, *b.right_image, cv::NORM_INF), 0.0) << "step " << k;
    }
    ASSERT_EQ(a.scan.has_value(), b.scan.has_value());
    if (a.scan) {
      ASSERT_EQ(a.scan->ranges, b.scan->ranges) << "step " << k;
    }
    ASSERT_TRUE(a.odometry && b.odometry);
    ASSERT_EQ(a.odometry->odom_T_robot.x, b.odometry->odom_T_robot.x);
    ASSERT_EQ(a.odometry->odom_T_robot.theta, b.odometry->odom_T_robot.theta);
  }
  Simulation other(scenario(true), 6);
  const auto c = other.step({0.0, 0.0}, 0.0);
  const auto d = Simulation(scenario(true), 5).step({0.0, 0.0}, 0.0);
  EXPECT_GT(cv::norm(*c.image, *d.image, cv::NORM_L1), 0.0);  // another seed, other noise
}

TEST(Simulation, AnImageTheCallerKeepsNeverChangesWhileADroppedOneLendsItsMemoryToTheNext) {
  Simulation simulation(scenario(true), 2);
  const auto first = simulation.step({0.3, 0.2}, 0.0);
  ASSERT_TRUE(first.image && first.right_image);
  const cv::Mat kept = *first.image;
  const cv::Mat kept_copy = kept.clone();
  const std::uint8_t* dropped_memory = nullptr;
  for (int k = 0; k < 6; ++k) {  // 0.4 s: six more frames, the robot moving and turning
    const auto readings = simulation.step({0.3, 0.2}, 1.0 / 15.0);
    ASSERT_TRUE(readings.image);
    EXPECT_NE(readings.image->data, kept.data) << "frame " << k;
    if (dropped_memory != nullptr) {
      EXPECT_EQ(readings.image->data, dropped_memory) << "frame " << k;  // the frame let go of last step
    }
    dropped_memory = readings.image->data;
  }
  EXPECT_EQ(cv::norm(kept, kept_copy, cv::NORM_INF), 0.0);
}

TEST(Simulation, GroundTruthCornersAreTheProjectionOfThePoster) {
  Simulation simulation(scenario(false), 1);
  simulation.step({0.0, 0.0}, 0.0);
  const auto truth = simulation.ground_truth();
  EXPECT_TRUE(truth.landmark_fully_visible);
  const auto camera = simulation.scenario().sensors.camera.pinhole();
  const auto pose = vsnav::sim::camera_pose_on_robot(truth.world_T_robot, simulation.scenario().sensors.camera.mount);
  const auto corners = simulation.scenario().world.posters[0].corners();
  for (int k = 0; k < 4; ++k) {
    const auto expected = camera.project(pose.world_T_optical().inverse() * corners[k]);
    ASSERT_TRUE(truth.landmark_corners[k].has_value());
    EXPECT_NEAR((*truth.landmark_corners[k] - *expected).norm(), 0.0, 1e-9);
  }
}

TEST(Simulation, ARobotDrivingIntoABoxStopsThereAndReportsTheCollision) {
  Simulation simulation(scenario(false), 1);
  for (int k = 0; k < 400; ++k) {  // 0.4 m/s for 16 s straight at the box at x = 4.2
    simulation.step({0.4, 0.0}, 0.04);
  }
  const auto truth = simulation.ground_truth();
  EXPECT_TRUE(truth.collided);
  EXPECT_LT(truth.world_T_robot.x, 4.2 - 0.25 + 1e-9);  // its front never passes the box face
  EXPECT_GT(truth.world_T_robot.x, 3.8);
  EXPECT_GT(truth.clearance, 0.0);
}

TEST(Simulation, TheRightCameraSeesThePosterShiftedByTheStereoDisparity) {
  auto with_stereo = scenario(true);
  with_stereo.sensors.camera.noise_sigma = 0.0;
  with_stereo.world.obstacles.clear();
  Simulation simulation(with_stereo, 1);
  const auto readings = simulation.step({0.0, 0.0}, 0.0);
  ASSERT_TRUE(readings.right_image.has_value());
  // The poster is ~8.9 m away: disparity f b / Z = 554 · 0.12 / 8.9 ≈ 7.5 px. Find the horizontal shift
  // that best aligns the two images over the poster's rows.
  const auto truth = simulation.ground_truth();
  const int top = static_cast<int>(truth.landmark_corners[0]->y()) + 3;
  const int bottom = static_cast<int>(truth.landmark_corners[3]->y()) - 3;
  const int left = static_cast<int>(truth.landmark_corners[0]->x()) + 3;
  const int right = static_cast<int>(truth.landmark_corners[1]->x()) - 3;
  const cv::Mat poster_left = (*readings.image)(cv::Range(top, bottom), cv::Range(left, right));
  int best_shift = -1;
  double best = 1e300;
  for (int shift = 0; shift <= 15; ++shift) {
    const cv::Mat poster_right =
        (*readings.right_image)(cv::Range(top, bottom), cv::Range(left - shift, right - shift));
    const double difference = cv::norm(poster_left, poster_right, cv::NORM_L1);
    if (difference < best) {
      best = difference;
      best_shift = shift;
    }
  }
  const auto pose = vsnav::sim::camera_pose_on_robot(truth.world_T_robot, with_stereo.sensors.camera.mount);
  const double depth = (pose.world_T_optical().inverse() * with_stereo.world.posters[0].center).z();
  const double expected = with_stereo.sensors.camera.pinhole().intrinsics().fu * 0.12 / depth;
  EXPECT_NEAR(best_shift, expected, 1.0);
}

}  // namespace
