#include "vsnav/navigation/motion_estimate.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "support/random.hpp"
#include "vision/stereo_room.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/se3.hpp"
#include "vsnav/sim/simulation.hpp"

namespace {

using vsnav::geometry::Pose2;
using vsnav::navigation::MotionEstimate;
using vsnav::navigation::MotionSource;
using vsnav::navigation::OdometryReading;
using vsnav::navigation::PlanarMotion;
using vsnav::navigation::SensorFrame;
using vsnav::navigation::StereoMotionEstimator;
using vsnav::navigation::StereoMotionParams;
using vsnav::navigation::WheelOdometry;
using vsnav::testutil::uniform;

SensorFrame frame(double stamp, std::optional<OdometryReading> odom) {
  SensorFrame f;
  f.stamp = stamp;
  f.odom = odom;
  return f;
}

TEST(WheelOdometry, IsInvalidUntilTheFirstReading) {
  WheelOdometry odometry;
  EXPECT_FALSE(odometry.update(frame(0.0, std::nullopt)).valid);
  EXPECT_TRUE(odometry.update(frame(0.1, OdometryReading{0.1, {1.0, 2.0, 0.5}, 0.0, 0.0})).valid);
}

TEST(WheelOdometry, MovesTheLastReadingToTheTickWithItsVelocity) {
  WheelOdometry odometry;
  odometry.update(frame(1.0, OdometryReading{1.0, {0.0, 0.0, 0.0}, 0.2, 0.0}));
  const auto estimate = odometry.update(frame(1.5, std::nullopt));
  EXPECT_NEAR(estimate.odom_T_robot.x, 0.1, 1e-12);  // 0.5 s at 0.2 m/s
  EXPECT_NEAR(estimate.odom_T_robot.y, 0.0, 1e-12);
  // A turn on the spot: the heading moves, the position does not.
  odometry.update(frame(2.0, OdometryReading{1.9, {0.0, 0.0, 0.0}, 0.0, 0.5}));
  const auto turned = odometry.update(frame(2.1, std::nullopt));
  EXPECT_NEAR(turned.odom_T_robot.theta, 0.1, 1e-12);  // 0.2 s since the reading at 0.5 rad/s
}

TEST(WheelOdometry, IgnoresReadingsOlderThanTheLast) {
  WheelOdometry odometry;
  odometry.update(frame(1.0, OdometryReading{1.0, {1.0, 0.0, 0.0}, 0.0, 0.0}));
  const auto estimate = odometry.update(frame(1.1, OdometryReading{0.5, {5.0, 0.0, 0.0}, 0.0, 0.0}));
  EXPECT_NEAR(estimate.odom_T_robot.x, 1.0, 1e-12);
}

TEST(WheelOdometry, RefusesNonFiniteReadings) {
  WheelOdometry odometry;
  EXPECT_THROW(odometry.update(frame(0.0, OdometryReading{0.0, {std::nan(""), 0.0, 0.0}, 0.0, 0.0})),
               vsnav::InputError);
}

TEST(MotionSource, NamesTheAvailableSources) {
  EXPECT_EQ(vsnav::navigation::motion_source_from_name("odometry"), vsnav::navigation::MotionSource::wheel_odometry);
  EXPECT_EQ(vsnav::navigation::motion_source_from_name("stereo"), vsnav::navigation::MotionSource::stereo);
  EXPECT_THAT([] { vsnav::navigation::motion_source_from_name("gps"); },
              ::testing::ThrowsMessage<vsnav::ConfigError>(::testing::HasSubstr("odometry or stereo")));
  EXPECT_EQ(vsnav::navigation::make_motion_estimator(vsnav::navigation::MotionSource::wheel_odometry)->name(),
            "odometry");
}

TEST(MotionSource, StereoNeedsAStereoPairOnTheRobot) {
  vsnav::navigation::MissionTarget target;
  EXPECT_THAT([&] { make_motion_estimator(MotionSource::stereo, {}, target); },
              ::testing::ThrowsMessage<vsnav::ConfigError>(::testing::HasSubstr("navigator.motion: stereo needs")));
  target.stereo_baseline = 0.12;
  EXPECT_EQ(make_motion_estimator(MotionSource::stereo, {}, target)->name(), "stereo");
}

TEST(PlanarMotion, RecoversAPlanarPoseAndMeasuresWhatLeavesThePlane) {
  vsnav::testutil::Rng rng(11);
  for (int i = 0; i < vsnav::testutil::property_cases(200); ++i) {
    const Pose2 a_T_b{uniform(rng, -2.0, 2.0), uniform(rng, -2.0, 2.0), uniform(rng, -3.1, 3.1)};
    const PlanarMotion planar = vsnav::navigation::planar_motion(vsnav::geometry::to_isometry3(a_T_b));
    EXPECT_NEAR(planar.a_T_b.x, a_T_b.x, 1e-12);
    EXPECT_NEAR(planar.a_T_b.y, a_T_b.y, 1e-12);
    EXPECT_NEAR(vsnav::geometry::angle_difference(planar.a_T_b.theta, a_T_b.theta), 0.0, 1e-12);
    EXPECT_NEAR(planar.vertical, 0.0, 1e-12);
    EXPECT_NEAR(planar.tilt, 0.0, 1e-6);  // acos near 1 loses half the digits
    // Lifted by h and pitched by φ about the robot's y axis after the planar motion.
    const double h = uniform(rng, -0.1, 0.1);
    const double phi = uniform(rng, 0.01, 0.3);
    Eigen::Isometry3d lifted = vsnav::geometry::to_isometry3(a_T_b);
    lifted.translation().z() = h;
    lifted.linear() = lifted.linear() * Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const PlanarMotion off = vsnav::navigation::planar_motion(lifted);
    EXPECT_NEAR(off.vertical, std::abs(h), 1e-12);
    EXPECT_NEAR(off.tilt, phi, 1e-9);
    EXPECT_NEAR(vsnav::geometry::angle_difference(off.a_T_b.theta, a_T_b.theta), 0.0, 1e-12);
  }
}

// --- The stereo estimator on rendered pairs (the thesis room with posters on every wall, a 0.12 m pair).

struct Drive {
  Pose2 truth;         // start_T_robot at the end, true
  Pose2 estimate;      // the estimator's pose at the end (odometry frame = the start pose)
  Pose2 wheels;        // wheel odometry on the same frames at the end
  int fallbacks = 0;   // estimates flagged as fallbacks
  int ticks = 0;
};

// One tick per camera frame under `command`, the frames built as a simulator adapter builds them; `wheels_bias`
// adds a constant error to every odometry reading's x after the first (a slipping, lying base).
Drive drive(vsnav::sim::Scenario scenario, const vsnav::geometry::UnicycleVelocity& command, double duration,
            const StereoMotionParams& params = {}, double wheels_bias = 0.0, bool blank_images = false) {
  vsnav::sim::Simulation simulation(scenario, 3);
  const vsnav::navigation::MissionTarget target = [&] {
    vsnav::navigation::MissionTarget t;
    t.camera = scenario.sensors.camera.pinhole();
    const auto& mount = scenario.sensors.camera.mount;
    t.robot_T_cam = vsnav::geometry::robot_T_cam(mount.x, mount.y, mount.z);
    t.stereo_baseline = scenario.sensors.stereo->baseline;
    return t;
  }();
  StereoMotionEstimator estimator(vsnav::vision::StereoRig(target.camera, *target.stereo_baseline),
                                  target.robot_T_cam, params);
  WheelOdometry wheels;  // on the same frames, for comparison
  const Pose2 world_T_start = simulation.ground_truth().world_T_robot;
  const double period = 1.0 / scenario.sensors.camera.rate_hz;
  const cv::Mat blank(scenario.sensors.camera.height, scenario.sensors.camera.width, CV_8UC1, cv::Scalar(128));
  Drive result;
  double dt = 0.0;
  while (simulation.time() < duration) {
    const vsnav::sim::SimulatedReadings readings = simulation.step(command, dt);
    dt = period;
    SensorFrame frame;
    frame.stamp = simulation.time();
    frame.image = blank_images ? blank : *readings.image;
    frame.stereo = blank_images ? blank : *readings.right_image;
    if (readings.odometry) {
      const auto& odometry = *readings.odometry;
      Pose2 pose = odometry.odom_T_robot;
      pose.x += result.ticks > 0 ? wheels_bias : 0.0;
      frame.odom = OdometryReading{odometry.stamp, pose, odometry.velocity.linear, odometry.velocity.angular};
    }
    result.wheels = wheels.update(frame).odom_T_robot;
    const MotionEstimate estimate = estimator.update(frame);
    EXPECT_TRUE(estimate.valid);
    result.estimate = estimate.odom_T_robot;
    result.fallbacks += estimate.fallback ? 1 : 0;
    ++result.ticks;
  }
  EXPECT_EQ(result.fallbacks, estimator.fallbacks());
  result.truth = vsnav::geometry::between(world_T_start, simulation.ground_truth().world_T_robot);
  return result;
}

double heading_error_deg(const Pose2& a, const Pose2& b) {
  return std::abs(vsnav::geometry::rad_to_deg(vsnav::geometry::angle_difference(a.theta, b.theta)));
}

vsnav::sim::Scenario furnished_room_with_poor_wheels() {
  vsnav::sim::Scenario scenario = vsnav::testutil::stereo_room(vsnav::testutil::RoomFurniture::posters);
  scenario.robot.start.theta = vsnav::geometry::deg_to_rad(15.0);
  scenario.sensors.odometry.wheel_radius_error = 0.03;
  scenario.sensors.odometry.track_width_error = 0.05;
  return scenario;
}

TEST(StereoMotionEstimator, MeasuresATurnOnTheSpotAsTheRobotsTurnNotTheCamerasPath) {
  // 40° on the spot: the camera, 0.1 m ahead of the axle, moves 7 cm; the robot does not. The wheels (track
  // width 5 % off) misread the turn by 0.44°. Measured: stereo 0.10°, 1.2 cm (the visual odometry's own error
  // on this turn, docs/vision.md).
  const Drive turn = drive(furnished_room_with_poor_wheels(), {0.0, -0.5}, 1.4);
  std::printf("turn %.1f deg: stereo heading error %.3f deg, position %.4f m; wheels %.3f deg\n",
              vsnav::geometry::rad_to_deg(turn.truth.theta), heading_error_deg(turn.estimate, turn.truth),
              (turn.estimate.translation() - turn.truth.translation()).norm(), heading_error_deg(turn.wheels, turn.truth));
  EXPECT_EQ(turn.fallbacks, 0);
  EXPECT_LT((turn.estimate.translation() - turn.truth.translation()).norm(), 0.025);
  EXPECT_LT(heading_error_deg(turn.estimate, turn.truth), 0.5 * heading_error_deg(turn.wheels, turn.truth));
}

TEST(StereoMotionEstimator, FollowsADriveAcrossTheRoom) {
  const Drive arc = drive(furnished_room_with_poor_wheels(), {0.3, -0.15}, 4.0);
  const double distance = arc.truth.translation().norm();
  const double error = (arc.estimate.translation() - arc.truth.translation()).norm();
  std::printf("arc over %.2f m: stereo %.4f m, %.3f deg; wheels %.4f m, %.3f deg\n", distance, error,
              heading_error_deg(arc.estimate, arc.truth),
              (arc.wheels.translation() - arc.truth.translation()).norm(), heading_error_deg(arc.wheels, arc.truth));
  EXPECT_EQ(arc.fallbacks, 0);
  EXPECT_GT(distance, 1.0);
  EXPECT_LT(error, 0.03 * distance);
  EXPECT_LT(heading_error_deg(arc.estimate, arc.truth), 1.0);
}

TEST(StereoMotionEstimator, FallsBackOnTheWheelsForPairsWithoutFeatures) {
  // Uniform images: nothing to match; every pair after the first is a fallback and the pose is the wheels'.
  const Drive blind = drive(furnished_room_with_poor_wheels(), {0.3, 0.0}, 1.0, {}, 0.0, true);
  EXPECT_EQ(blind.fallbacks, blind.ticks - 1);
  EXPECT_NEAR(blind.estimate.x, blind.wheels.x, 1e-9);
  EXPECT_NEAR(blind.estimate.y, blind.wheels.y, 1e-9);
  EXPECT_NEAR(blind.estimate.theta, blind.wheels.theta, 1e-9);
}

TEST(StereoMotionEstimator, RefusesAStepThatDisagreesGrosslyWithTheWheels) {
  // The wheels jump 0.5 m between the first two readings and are then right again: the images disagree with
  // the jump, far beyond max_wheel_disagreement. That step is refused and taken from the wheels; the images
  // give the others.
  const Drive jump = drive(furnished_room_with_poor_wheels(), {0.3, 0.0}, 1.0, {}, 0.5);
  EXPECT_EQ(jump.fallbacks, 1);
  EXPECT_NEAR(jump.estimate.x - jump.truth.x, 0.5, 0.02);  // the refused step's error, and no more
  StereoMotionParams trusting;
  trusting.max_wheel_disagreement = 10.0;
  const Drive trusted = drive(furnished_room_with_poor_wheels(), {0.3, 0.0}, 1.0, trusting, 0.5);
  EXPECT_EQ(trusted.fallbacks, 0);
  EXPECT_NEAR(trusted.estimate.x, trusted.truth.x, 0.02);
}

TEST(StereoMotionEstimator, UsesTheWheelsBetweenPairsAndDoesNotCountThem) {
  vsnav::navigation::MissionTarget target;
  StereoMotionEstimator estimator(vsnav::vision::StereoRig(target.camera, 0.12), target.robot_T_cam);
  const cv::Mat blank(480, 640, CV_8UC1, cv::Scalar(128));
  SensorFrame first = frame(0.0, OdometryReading{0.0, {0.0, 0.0, 0.0}, 0.2, 0.0});
  first.image = blank;
  first.stereo = blank;
  EXPECT_FALSE(estimator.update(first).fallback);  // the first pair has nothing to be compared with
  const MotionEstimate between_pairs = estimator.update(frame(0.5, OdometryReading{0.5, {0.1, 0.0, 0.0}, 0.2, 0.0}));
  EXPECT_FALSE(between_pairs.fallback);
  EXPECT_NEAR(between_pairs.odom_T_robot.x, 0.1, 1e-12);
  EXPECT_EQ(estimator.fallbacks(), 0);
}

TEST(StereoMotionParams, NamesTheBadFieldUnderItsPrefix) {
  StereoMotionParams params;
  params.max_tilt_step = 0.0;
  EXPECT_THAT([&] { validate(params, "navigator.stereo"); },
              ::testing::ThrowsMessage<vsnav::ConfigError>(::testing::HasSubstr("navigator.stereo.max_tilt_step")));
  params = {};
  params.odometry.ransac.min_inliers = 2;
  EXPECT_THAT([&] { validate(params, "navigator.stereo"); },
              ::testing::ThrowsMessage<vsnav::ConfigError>(::testing::HasSubstr("navigator.stereo.ransac.min_inliers")));
}

}  // namespace
