#include "vsnav/vision/stereo_odometry.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "vision/stereo_room.hpp"
#include "vision/stereo_scene.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/pose2.hpp"
#include "vsnav/sim/scenario.hpp"
#include "vsnav/sim/simulation.hpp"

namespace vsnav::vision {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

using testutil::RoomFurniture;
using testutil::stereo_room;

StereoRig rig_of(const sim::Scenario& scenario) {
  return {scenario.sensors.camera.pinhole(), scenario.sensors.stereo->baseline};
}

Eigen::Isometry3d world_T_left_camera(const sim::Simulation& simulation) {
  return sim::camera_pose_on_robot(simulation.ground_truth().world_T_robot, simulation.scenario().sensors.camera.mount)
      .world_T_optical();
}

struct DriveResult {
  int frames = 0;
  int failures = 0;
  double distance_m = 0.0;           // travelled by the left camera
  double position_error_m = 0.0;     // of the chained VO motions at the end
  double rotation_error_deg = 0.0;
  double heading_error_deg = 0.0;    // of the rotation about the vertical (the level camera's y axis) alone
  double circle_inlier_ratio = 0.0;  // inliers over closed circles, mean over frames
  double wheel_position_error_m = 0.0;    // of the wheel odometry at the end, on the floor plane
  double wheel_heading_error_deg = 0.0;
};

// Drives the scenario's robot under `command(t)` for `duration` [s], one step per camera frame, chains the VO
// motions from the first frame and compares the end with the true left-camera pose.
DriveResult drive(const sim::Scenario& scenario, const std::function<geometry::UnicycleVelocity(double)>& command,
                  double duration, const StereoOdometryParams& params = {}) {
  sim::Simulation simulation(scenario, 3);
  const geometry::Pose2 world_T_robot_start = simulation.ground_truth().world_T_robot;
  geometry::Pose2 odom_T_robot;
  StereoOdometry odometry(rig_of(scenario), params);
  const double period = 1.0 / scenario.sensors.camera.rate_hz;
  DriveResult result;
  Eigen::Isometry3d world_T_start = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d start_T_estimate = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d world_T_last = Eigen::Isometry3d::Identity();
  double ratio_sum = 0.0;
  for (double t = 0.0; t < duration; t += period) {
    const sim::SimulatedReadings readings = simulation.step(command(t), period);
    // The camera fires at the step's end (its frame period is the step), so the truth is the pose after the step.
    const Eigen::Isometry3d world_T_now = world_T_left_camera(simulation);
    if (readings.odometry) {
      odom_T_robot = readings.odometry->odom_T_robot;
    }
    if (!readings.image || !readings.right_image) {
      ADD_FAILURE() << "no stereo pair at t = " << t;
      return result;
    }
    const std::optional<StereoMotion> motion = odometry.update(*readings.image, *readings.right_image);
    if (result.frames == 0) {
      world_T_start = world_T_now;
    } else {
      result.distance_m += (world_T_now.translation() - world_T_last.translation()).norm();
      if (motion) {
        start_T_estimate = start_T_estimate * motion->prev_T_cur;
        ratio_sum += static_cast<double>(odometry.last_stats().inliers) / odometry.last_stats().circles;
      } else {
        ++result.failures;
      }
    }
    world_T_last = world_T_now;
    ++result.frames;
  }
  const Eigen::Isometry3d start_T_truth = world_T_start.inverse() * world_T_last;
  result.position_error_m = (start_T_truth.translation() - start_T_estimate.translation()).norm();
  result.rotation_error_deg = geometry::rad_to_deg(testutil::rotation_error(start_T_truth, start_T_estimate));
  // The level camera's heading: the rotation about its y axis (down), from where its z axis points.
  const auto heading = [](const Eigen::Isometry3d& a_T_b) {
    return std::atan2(a_T_b.rotation()(0, 2), a_T_b.rotation()(2, 2));
  };
  result.heading_error_deg =
      std::abs(geometry::rad_to_deg(geometry::angle_difference(heading(start_T_estimate), heading(start_T_truth))));
  const geometry::Pose2 start_T_robot = geometry::between(world_T_robot_start, simulation.ground_truth().world_T_robot);
  result.wheel_position_error_m = (start_T_robot.translation() - odom_T_robot.translation()).norm();
  result.wheel_heading_error_deg =
      std::abs(geometry::rad_to_deg(geometry::angle_difference(odom_T_robot.theta, start_T_robot.theta)));
  result.circle_inlier_ratio = ratio_sum / std::max(1, result.frames - 1 - result.failures);
  return result;
}

TEST(StereoOdometry, GivesNothingForTheFirstPairAndAfterAReset) {
  const sim::Scenario scenario = stereo_room();
  sim::Simulation simulation(scenario, 1);
  StereoOdometry odometry(rig_of(scenario));
  const auto first = simulation.step({0.0, 0.0}, 0.1);
  EXPECT_FALSE(odometry.update(*first.image, *first.right_image).has_value());
  EXPECT_GT(odometry.last_stats().stereo_matches, 100);
  const auto second = simulation.step({0.0, 0.0}, 0.1);
  EXPECT_TRUE(odometry.update(*second.image, *second.right_image).has_value());
  odometry.reset();
  EXPECT_FALSE(odometry.update(*second.image, *second.right_image).has_value());
}

TEST(StereoOdometry, DoesNotDriftWhileTheRobotStandsStill) {
  // Only the pixel noise (σ = 2 grey levels) changes between the pairs, all compared with one keyframe: the
  // chained motions stay within the error of a single estimate (measured: 1.4 mm, 0.01°).
  const DriveResult result = drive(stereo_room(), [](double) { return geometry::UnicycleVelocity{}; }, 2.0);
  EXPECT_EQ(result.failures, 0);
  EXPECT_LT(result.position_error_m, 0.005);
  EXPECT_LT(result.rotation_error_deg, 0.05);
}

TEST(StereoOdometry, KeyframesBeatChainingConsecutivePairs) {
  // The same drive with a new keyframe at every pair (the thesis's frame-to-frame scheme): the per-frame
  // errors add up.
  const auto command = [](double t) { return geometry::UnicycleVelocity{0.3, 0.2 * std::sin(0.8 * t)}; };
  StereoOdometryParams frame_to_frame;
  frame_to_frame.keyframe_translation = 1e-6;
  const DriveResult keyframes = drive(stereo_room(), command, 4.0);
  const DriveResult consecutive = drive(stereo_room(), command, 4.0, frame_to_frame);
  std::printf("over %.2f m: keyframes %.4f m, %.3f deg; consecutive pairs %.4f m, %.3f deg\n", keyframes.distance_m,
              keyframes.position_error_m, keyframes.rotation_error_deg, consecutive.position_error_m,
              consecutive.rotation_error_deg);
  EXPECT_LT(keyframes.position_error_m, consecutive.position_error_m);
}

// An S-curve across the room at 0.3 m/s, then a 20° turn on the spot: the drift of the chained motions.
TEST(StereoOdometry, FollowsARenderedDriveWithSmallDriftPerMetre) {
  const auto command = [](double t) {
    if (t < 8.0) {
      return geometry::UnicycleVelocity{0.3, 0.2 * std::sin(0.8 * t)};
    }
    return geometry::UnicycleVelocity{0.0, -0.5};
  };
  const DriveResult result = drive(stereo_room(), command, 8.7);
  const DriveResult furnished = drive(stereo_room(RoomFurniture::posters), command, 8.7);
  std::printf("furnished room: position error %.4f m (%.2f %%), rotation error %.3f deg (heading %.3f), %d failures\n",
              furnished.position_error_m, 100.0 * furnished.position_error_m / furnished.distance_m,
              furnished.rotation_error_deg, furnished.heading_error_deg, furnished.failures);
  std::printf("stereo VO over %.2f m (%d frames): position error %.4f m (%.2f %% of the distance), rotation "
              "error %.3f deg (heading %.3f deg), %d failures, inliers/circles %.3f; wheel odometry %.4f m, %.3f deg\n",
              result.distance_m, result.frames, result.position_error_m,
              100.0 * result.position_error_m / result.distance_m, result.rotation_error_deg, result.heading_error_deg,
              result.failures, result.circle_inlier_ratio, result.wheel_position_error_m, result.wheel_heading_error_deg);
  // Measured (ORB) over camera-noise seeds 1-6: bare room 1.1-7.1 % of the distance and 0.4-2.8° (seed 3: 1.1 %,
  // 0.41°); furnished room 0.37-0.76 % and 0.13-0.27°. The bare room's drift is mostly the yaw of the first metre,
  // where nearly every feature lies on the far wall 6 m away and a sideways motion is hard to tell from a turn:
  // how much depends on the noise, so its bounds cover the spread; with posters on every wall the estimate is
  // well conditioned and the bounds are tight.
  EXPECT_EQ(result.failures, 0);
  EXPECT_GT(result.distance_m, 2.0);
  EXPECT_LT(result.position_error_m, 0.08 * result.distance_m);
  EXPECT_LT(result.rotation_error_deg, 3.0);
  EXPECT_EQ(furnished.failures, 0);
  EXPECT_LT(furnished.position_error_m, 0.015 * furnished.distance_m);
  EXPECT_LT(furnished.rotation_error_deg, 0.5);
  EXPECT_GT(result.circle_inlier_ratio, 0.8) << "circle matching should leave few outliers to RANSAC";
}

// What stereo buys against wheels whose radius is 3 % and track width 5 % off (the turn rate reads 2 % low), with
// the default white noise. On a turn on the spot the wheels' heading error grows with the angle; the images
// measure the turn directly (measured: 0.035° against 0.44° over 40°). In the bare room the same turn ends
// facing a smooth corner and the stereo heading is off by 2°: VO needs texture.
TEST(StereoOdometry, MeasuresATurnOnTheSpotBetterThanWheelsWithSystematicErrors) {
  sim::Scenario scenario = stereo_room(RoomFurniture::posters);
  scenario.robot.start.theta = geometry::deg_to_rad(15.0);
  scenario.sensors.odometry.wheel_radius_error = 0.03;
  scenario.sensors.odometry.track_width_error = 0.05;
  const DriveResult turn = drive(scenario, [](double) { return geometry::UnicycleVelocity{0.0, -0.5}; }, 1.4);
  std::printf("40° turn: stereo VO heading %.3f deg (3-D rotation %.3f deg, position %.4f m), wheel odometry heading "
              "%.3f deg\n",
              turn.heading_error_deg, turn.rotation_error_deg, turn.position_error_m, turn.wheel_heading_error_deg);
  EXPECT_EQ(turn.failures, 0);
  EXPECT_LT(turn.heading_error_deg, 0.5 * turn.wheel_heading_error_deg);
}

TEST(StereoOdometry, RejectsImagesOfTheWrongSizeOrType) {
  const sim::Scenario scenario = stereo_room();
  StereoOdometry odometry(rig_of(scenario));
  const cv::Mat good(480, 640, CV_8UC1, cv::Scalar(128));
  EXPECT_THAT([&] { odometry.update(good, cv::Mat(240, 320, CV_8UC1)); },
              ThrowsMessage<InputError>(HasSubstr("640×480")));
  EXPECT_THAT([&] { odometry.update(cv::Mat(480, 640, CV_8UC3), good); },
              ThrowsMessage<InputError>(HasSubstr("8-bit grey")));
}

TEST(StereoOdometryParams, NamesAnUnknownFeatureAndBadNestedFields) {
  const StereoRig rig = testutil::simulator_stereo_rig();
  EXPECT_THAT([&] { StereoOdometry(rig, StereoOdometryParams{.features = "harris"}); },
              ThrowsMessage<ConfigError>(HasSubstr("stereo_odometry.features: unknown features 'harris'")));
  EXPECT_THAT([&] { StereoOdometry(rig, StereoOdometryParams{.max_features = -1}); },
              ThrowsMessage<ConfigError>(HasSubstr("stereo_odometry.max_features")));
  StereoOdometryParams bad_ransac;
  bad_ransac.ransac.min_inliers = 1;
  EXPECT_THAT([&] { StereoOdometry(rig, bad_ransac); },
              ThrowsMessage<ConfigError>(HasSubstr("stereo_odometry.ransac.min_inliers")));
}

}  // namespace
}  // namespace vsnav::vision
