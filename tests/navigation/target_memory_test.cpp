#include "vsnav/navigation/target_memory.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "navigation_scene.hpp"
#include "support/random.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/homography.hpp"
#include "vsnav/sim/odometry_model.hpp"

namespace {

namespace scene = vsnav::navigation::testscene;
using vsnav::geometry::Pose2;
using vsnav::navigation::TargetEstimate;
using vsnav::navigation::TargetMemory;
using vsnav::navigation::TargetMemoryParams;
using vsnav::navigation::TargetModel;
using vsnav::navigation::TargetState;
using scene::odom_T_cam;

double max_corner_error(const vsnav::vision::Quad& a, const vsnav::vision::Quad& b) {
  double error = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    error = std::max(error, (a[i] - b[i]).norm());
  }
  return error;
}

// The largest angle between the rays of corresponding corners, as pixels at the image centre (f · angle): far
// outside the image a pixel distance says little (a corner at grazing angle moves hundreds of pixels for a
// fraction of a degree), an angle says the same everywhere.
double max_ray_error_px(const vsnav::vision::Quad& a, const vsnav::vision::Quad& b) {
  const vsnav::geometry::PinholeCamera camera = scene::camera();
  double error = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector3d ray_a = camera.unproject(a[i]).normalized();
    const Eigen::Vector3d ray_b = camera.unproject(b[i]).normalized();
    error = std::max(error, std::atan2(ray_a.cross(ray_b).norm(), ray_a.dot(ray_b)));
  }
  return camera.intrinsics().fu * error;
}

// A drive from `start` at υ = 0.3 m/s, ω = `omega`, `steps` steps of 0.1 s.
std::vector<Pose2> drive(const Pose2& start, double omega, int steps) {
  std::vector<Pose2> poses{start};
  for (int k = 0; k < steps; ++k) {
    poses.push_back(vsnav::geometry::unicycle_motion(poses.back(), 0.3, omega, 0.1));
  }
  return poses;
}

TEST(TargetMemory, MeasuresThePlaneDistanceFromOdometryWhileTheTargetIsVisible) {
  TargetMemory memory(scene::target());
  EXPECT_FALSE(memory.plane_distance_measured());
  const Pose2 start{2.0, -0.1, 0.07};
  for (const Pose2& pose : drive(start, 0.02, 15)) {  // 1.5 m, exact odometry
    memory.update(scene::exact_observation(pose), odom_T_cam(vsnav::geometry::between(start, pose)));
  }
  ASSERT_TRUE(memory.plane_distance_measured());
  // The goal camera is at x = 5.3, the poster at x = 7: d* = 1.7 m (exact homographies and odometry).
  EXPECT_NEAR(memory.plane_distance(), 1.7, 1e-6);
  // The normal of the poster in the goal camera frame is its optical axis (the goal faces the poster).
  EXPECT_NEAR((memory.plane_normal() - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-6);
}

TEST(TargetMemory, ThePlaneDistanceIsTheMedianOfTheLatestPairs) {
  // Odometry 10 % long after the first metre: the default window keeps the median on the earlier, right
  // pairs; a window of two follows the latest pairs, which measure 10 % more.
  const auto measured_with_window = [](int pairs) {
    TargetMemoryParams params;
    params.plane_distance_pairs = pairs;
    TargetMemory memory(scene::target(), params);
    const Pose2 start{1.8, 0.0, 0.0};
    for (const Pose2& pose : drive(start, 0.0, 100)) {  // 3 m straight at the poster
      const double travelled = pose.x - start.x;
      const double odometry = travelled < 1.7 ? travelled : 1.7 + 1.1 * (travelled - 1.7);
      memory.update(scene::exact_observation(pose), odom_T_cam({odometry, 0.0, 0.0}));
    }
    return memory.plane_distance();
  };
  EXPECT_NEAR(measured_with_window(32), 1.7, 1e-6);
  EXPECT_NEAR(measured_with_window(2), 1.1 * 1.7, 1e-6);
}

TEST(TargetMemory, TheVisibleTargetGivesThePoseRelativeToTheGoal) {
  TargetMemoryParams params;
  params.goal_filter_gain = 1.0;  // each view alone: the decomposition itself is under test
  TargetMemory memory(scene::target(), params);
  const Pose2 start{2.0, -0.1, 0.07};
  const std::vector<Pose2> poses = drive(start, 0.02, 15);
  TargetEstimate estimate;
  for (const Pose2& pose : poses) {
    estimate = memory.update(scene::exact_observation(pose), odom_T_cam(vsnav::geometry::between(start, pose)));
  }
  EXPECT_EQ(estimate.state, TargetState::visible);
  const Eigen::Isometry3d truth = scene::world_T_cam(scene::kGoal).inverse() * scene::world_T_cam(poses.back());
  EXPECT_NEAR((estimate.desired_T_current.translation() - truth.translation()).norm(), 0.0, 1e-6);
  EXPECT_NEAR((estimate.desired_T_current.linear() - truth.linear()).norm(), 0.0, 1e-9);
}

TEST(TargetMemory, TheAveragedGoalFollowsThePlaneDistanceWhenItIsMeasured) {
  // Exact views, exact odometry: every view puts the goal at the same place in the odometry frame, also
  // across the jump of d* from its initial guess to the measured value (the average is rescaled then).
  TargetMemory memory(scene::target());
  const Pose2 start{2.0, -0.1, 0.07};
  const std::vector<Pose2> poses = drive(start, 0.02, 40);
  TargetEstimate estimate;
  for (const Pose2& pose : poses) {
    estimate = memory.update(scene::exact_observation(pose), odom_T_cam(vsnav::geometry::between(start, pose)));
  }
  ASSERT_TRUE(memory.plane_distance_measured());
  const Eigen::Isometry3d truth = scene::world_T_cam(scene::kGoal).inverse() * scene::world_T_cam(poses.back());
  // The views before d* was measured (the first 0.4 m) put the goal where d* = 2 m said; their average, carried
  // over at the measurement, has converged to the exact views of the last 0.8 m.
  EXPECT_NEAR((estimate.desired_T_current.translation() - truth.translation()).norm(), 0.0, 0.005);
  EXPECT_NEAR((estimate.desired_T_current.linear() - truth.linear()).norm(), 0.0, 1e-3);
}

TEST(TargetMemory, TheGoalIsAveragedOverTheViewsSoThatAViewsJitterIsDamped) {
  // The robot stands still at 2 m from the goal and the views alternate between the truth shifted 10 cm to
  // either side (the lateral jitter of a small poster's homography): the goal estimate stays within 2 cm.
  TargetMemoryParams params;
  params.initial_plane_distance = 1.7;  // d* right from the start: only the jitter is averaged
  TargetMemory memory(scene::target(), params);
  const Pose2 robot{3.2, 0.3, 0.0};
  double worst = 0.0;
  for (int k = 0; k < 60; ++k) {
    const Pose2 seen{robot.x, robot.y + (k % 2 == 0 ? 0.1 : -0.1), robot.theta};
    const TargetEstimate estimate = memory.update(scene::exact_observation(seen), odom_T_cam({}));
    const Eigen::Isometry3d truth = scene::world_T_cam(scene::kGoal).inverse() * scene::world_T_cam(robot);
    if (k >= 20) {  // after the first views, whose average is still settling
      worst = std::max(worst, (estimate.desired_T_current.translation() - truth.translation()).norm());
    }
  }
  EXPECT_LT(worst, 0.02);
}

TEST(TargetMemory, VirtualCornersFollowTheTruthExactlyWithExactOdometry) {
  vsnav::testutil::Rng rng(11);
  for (int trial = 0; trial < vsnav::testutil::property_cases(20); ++trial) {
    SCOPED_TRACE(trial);
    TargetMemory memory(scene::target());
    const Pose2 start{vsnav::testutil::uniform(rng, 1.5, 2.5), vsnav::testutil::uniform(rng, -0.5, 0.5),
                      vsnav::testutil::uniform(rng, -0.2, 0.2)};
    // 0.6 m while seen: longer than memory.min_baseline, so that d* is measured.
    const std::vector<Pose2> seen = drive(start, vsnav::testutil::uniform(rng, -0.05, 0.05), 20);
    for (const Pose2& pose : seen) {
      memory.update(scene::exact_observation(pose), odom_T_cam(vsnav::geometry::between(start, pose)));
    }
    ASSERT_TRUE(memory.plane_distance_measured());
    // Lost: a turn away and back that keeps every corner in front of the camera.
    for (const Pose2& pose : drive(seen.back(), vsnav::testutil::uniform(rng, -0.6, 0.6), 8)) {
      const TargetEstimate estimate =
          memory.update(scene::lost_observation(), odom_T_cam(vsnav::geometry::between(start, pose)));
      ASSERT_EQ(estimate.state, TargetState::estimated);
      const auto truth = scene::pixels(pose);
      if (truth && estimate.corners) {
        EXPECT_LT(max_corner_error(*estimate.corners, *truth), 1e-6);  // H_lost is exact for exact motion
      }
    }
  }
}

TEST(TargetMemory, ATargetExpectedWhereARouteTaughtItIsEstimatedExactlyBeforeItIsSeen) {
  vsnav::testutil::Rng rng(5);
  for (const bool known_size : {true, false}) {
    for (int trial = 0; trial < vsnav::testutil::property_cases(20); ++trial) {
      SCOPED_TRACE(trial);
      TargetMemory memory(scene::target(known_size));
      // The robot 1–2.5 m before the goal, off to a side and turned; its odometry frame its own.
      const Pose2 robot{scene::kGoal.x - vsnav::testutil::uniform(rng, 1.0, 2.5),
                        scene::kGoal.y + vsnav::testutil::uniform(rng, -0.8, 0.8), vsnav::testutil::uniform(rng, -1.0, 1.0)};
      const Pose2 odom_T_world{vsnav::testutil::uniform(rng, -3.0, 3.0), vsnav::testutil::uniform(rng, -3.0, 3.0),
                               vsnav::testutil::uniform(rng, -3.0, 3.0)};
      memory.expect_at(odom_T_cam(odom_T_world * scene::kGoal));
      EXPECT_FALSE(memory.has_seen());
      const TargetEstimate estimate = memory.update(scene::lost_observation(), odom_T_cam(odom_T_world * robot));
      ASSERT_EQ(estimate.state, TargetState::estimated);
      // The goal, from odometry alone, exactly.
      const Eigen::Isometry3d goal_T_robot_cam = scene::world_T_cam(scene::kGoal).inverse() * scene::world_T_cam(robot);
      EXPECT_LT((estimate.desired_T_current.matrix() - goal_T_robot_cam.matrix()).norm(), 1e-9);
      const auto truth = scene::pixels(robot);
      ASSERT_TRUE(truth.has_value());
      ASSERT_TRUE(estimate.corners.has_value());
      // The virtual target: exact with the poster's size (PnP's plane); with the initial guess of d* it is off.
      if (known_size) {
        EXPECT_LT(max_corner_error(*estimate.corners, *truth), 1e-6);
      }
    }
  }
}

// [m] where the estimate puts the goal camera in the odometry frame, for the camera at `odom_T_camera`.
Eigen::Vector3d goal_camera_in_odom(const TargetEstimate& estimate, const Eigen::Isometry3d& odom_T_camera) {
  return (odom_T_camera * estimate.desired_T_current.inverse()).translation();
}

TEST(TargetMemory, AnExpectedGoalIsMovedByAFarViewInProportionToItsSizeAndByAViewAtTheGoalAllTheWay) {
  TargetMemoryParams params;
  params.model = TargetModel::known_target;
  const Eigen::Isometry3d expected = odom_T_cam(scene::kGoal);
  // Views whose odometry is 0.5 m off sideways: each puts the goal 0.5 m from where the route taught it.
  const auto off_by = [](const Pose2& robot) { return odom_T_cam(Pose2{robot.x, robot.y + 0.5, robot.theta}); };
  const Pose2 far{scene::kGoal.x - 3.0, scene::kGoal.y, 0.0};  // 4.8 m from the poster, the goal 1.8 m
  const double far_area = (1.8 / 4.8) * (1.8 / 4.8);
  // The view at the goal is the reference itself (no corner shift): it alone says where the goal is.
  const double far_weight = params.goal_filter_gain * far_area;
  for (const auto& [robot, weight] : {std::pair{far, far_weight}, std::pair{scene::kGoal, 1.0}}) {
    TargetMemory memory(scene::target(true), params);
    memory.expect_at(expected);
    const TargetEstimate estimate = memory.update(scene::exact_observation(robot), off_by(robot));
    ASSERT_EQ(estimate.state, TargetState::visible);
    const double moved = (goal_camera_in_odom(estimate, off_by(robot)) - expected.translation()).norm();
    EXPECT_NEAR(moved, weight * 0.5, 0.002);
  }
  // Without a route's expectation the first view is the goal.
  TargetMemory unexpected(scene::target(true), params);
  const TargetEstimate first = unexpected.update(scene::exact_observation(far), off_by(far));
  EXPECT_NEAR((goal_camera_in_odom(first, off_by(far)) - expected.translation()).norm(), 0.5, 0.002);
}

// The mean distance [px] of the corners of `robot`'s exact view from the reference's.
double corner_shift_px(const Pose2& robot) {
  const vsnav::vision::Quad seen = scene::exact_observation(robot).corners;
  const vsnav::vision::Quad reference = scene::target().reference_corners;
  double shift = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    shift += 0.25 * (seen[i] - reference[i]).norm();
  }
  return shift;
}

TEST(TargetMemory, ViewsAtTheGoalCorrectWhatTheAverageOfFarViewsPutThere) {
  // Far views carry a bias (the tracker's error grows with the image's difference from the reference): here each
  // sees the robot 10 cm to the side of where it is. Then the robot drives to 2 cm from the goal, where its views
  // are exact: in a second (15 views) the average of 60 far views has given way to them.
  TargetMemoryParams params;
  params.initial_plane_distance = 1.7;
  TargetMemory memory(scene::target(), params);
  const Pose2 far{3.2, 0.3, 0.0};
  for (int k = 0; k < 60; ++k) {
    memory.update(scene::exact_observation(Pose2{far.x, far.y + 0.1, far.theta}), odom_T_cam(far));
  }
  const Pose2 near{scene::kGoal.x - 0.02, scene::kGoal.y + 0.005, 0.003};
  TargetEstimate estimate;
  for (int k = 0; k < 15; ++k) {
    estimate = memory.update(scene::exact_observation(near), odom_T_cam(near));
  }
  const Eigen::Isometry3d truth = scene::world_T_cam(scene::kGoal).inverse() * scene::world_T_cam(near);
  EXPECT_LT((estimate.desired_T_current.translation() - truth.translation()).norm(), 0.001);
}

TEST(TargetMemory, AViewWhoseCornersAreTheTrustedShiftFromTheReferenceWeighsOneHalf) {
  const Pose2 near{scene::kGoal.x - 0.1, scene::kGoal.y, 0.0};
  TargetMemoryParams params;
  params.initial_plane_distance = 1.7;
  params.trusted_view_shift = corner_shift_px(near);
  ASSERT_GT(params.trusted_view_shift, 2.0);  // a real shift, not the reference itself
  // The first view starts the average; the second, with its odometry 4 cm off, moves it by half of that.
  TargetMemory memory(scene::target(), params);
  memory.update(scene::exact_observation(near), odom_T_cam(near));
  const Pose2 off{near.x, near.y + 0.04, near.theta};
  const TargetEstimate estimate = memory.update(scene::exact_observation(near), odom_T_cam(off));
  const Eigen::Vector3d goal = odom_T_cam(scene::kGoal).translation();
  EXPECT_NEAR((goal_camera_in_odom(estimate, odom_T_cam(off)) - goal).norm(), 0.5 * 0.04, 1e-4);
}

TEST(TargetMemory, AnExpectationComesTooLateOnceTheTargetIsSeen) {
  const Pose2 robot{scene::kGoal.x - 1.5, scene::kGoal.y + 0.2, 0.1};
  const Pose2 later{robot.x + 0.3, robot.y, 0.3};
  TargetMemory memory(scene::target(true));
  TargetMemory expecting(scene::target(true));
  for (TargetMemory* m : {&memory, &expecting}) {
    m->update(scene::exact_observation(robot), odom_T_cam(robot));
  }
  expecting.expect_at(odom_T_cam(Pose2{0.0, 0.0, 0.0}));  // far from where the view put the goal
  const TargetEstimate seen = memory.update(scene::lost_observation(), odom_T_cam(later));
  const TargetEstimate expected = expecting.update(scene::lost_observation(), odom_T_cam(later));
  ASSERT_EQ(expected.state, TargetState::estimated);
  EXPECT_EQ((expected.desired_T_current.matrix() - seen.desired_T_current.matrix()).norm(), 0.0);
}

// The check: virtual corners within a few pixels after 2 m of odometry at the simulator's default noise.
void expect_virtual_target_after_two_metres(TargetModel model, double tolerance_px) {
  TargetMemoryParams params;
  params.model = model;
  TargetMemory memory(scene::target(model == TargetModel::known_target), params);
  vsnav::sim::OdometryModel odometry(vsnav::sim::OdometryConfig{}, 3);
  const double dt = 0.02;  // 50 Hz, the simulator's default odometry rate
  Pose2 world_T_robot{2.0, -0.1, 0.07};
  double travelled = 0.0;
  double worst = 0.0;
  int k = 0;
  // Seen for 1.5 m while approaching, then lost while the robot swerves 2 m round an imaginary box.
  while (travelled < 3.5) {
    const double omega = travelled < 1.5 ? 0.0 : (travelled < 2.5 ? 0.35 : -0.35);
    const vsnav::geometry::UnicycleVelocity velocity{0.3, omega};
    world_T_robot = vsnav::geometry::integrate_unicycle(world_T_robot, velocity, dt);
    const auto reading = odometry.measure(velocity, dt, k * dt);
    travelled += 0.3 * dt;
    ++k;
    if (k % 5 != 0) {
      continue;  // the camera at 10 Hz
    }
    const Eigen::Isometry3d camera = odom_T_cam(reading.odom_T_robot);
    if (travelled < 1.5) {
      memory.update(scene::exact_observation(world_T_robot), camera);
      continue;
    }
    const TargetEstimate estimate = memory.update(scene::lost_observation(), camera);
    ASSERT_EQ(estimate.state, TargetState::estimated);
    const auto truth = scene::pixels(world_T_robot);
    ASSERT_TRUE(truth && estimate.corners);
    worst = std::max(worst, max_ray_error_px(*estimate.corners, *truth));
  }
  EXPECT_LT(worst, tolerance_px);
  ::testing::Test::RecordProperty("worst_virtual_corner_error_px", std::to_string(worst));
}

TEST(TargetMemory, UnknownPlaneVirtualCornersStayWithinAFewPixelsAfterTwoMetresOfNoisyOdometry) {
  // 1 % wheel and track errors and white velocity noise over 2 m with two 67° turns: about 0.3°, 3 px at
  // f = 554 px; 8 px (0.8°) leaves room for other seeds.
  expect_virtual_target_after_two_metres(TargetModel::unknown_plane, 8.0);
}

TEST(TargetMemory, KnownTargetVirtualCornersStayWithinAFewPixelsAfterTwoMetresOfNoisyOdometry) {
  expect_virtual_target_after_two_metres(TargetModel::known_target, 8.0);
}

TEST(TargetMemory, KnownTargetHasItsPlaneDistanceFromTheStart) {
  TargetMemoryParams params;
  params.model = TargetModel::known_target;
  const TargetMemory memory(scene::target(true), params);
  EXPECT_TRUE(memory.plane_distance_measured());
  EXPECT_NEAR(memory.plane_distance(), 1.7, 1e-6);
}

TEST(TargetMemory, KnownTargetNeedsThePosterSize) {
  TargetMemoryParams params;
  params.model = TargetModel::known_target;
  EXPECT_THROW(TargetMemory(scene::target(false), params), vsnav::ConfigError);
}

TEST(TargetMemory, WithoutLossHandlingALostTargetIsAbsent) {
  TargetMemoryParams params;
  params.loss_handling = false;
  TargetMemory memory(scene::target(), params);
  const Pose2 pose{3.0, 0.0, 0.0};
  EXPECT_EQ(memory.update(scene::exact_observation(pose), odom_T_cam({})).state, TargetState::visible);
  EXPECT_EQ(memory.update(scene::lost_observation(), odom_T_cam({0.1, 0.0, 0.0})).state, TargetState::absent);
}

TEST(TargetMemory, NeverSeenIsAbsentAndNoImageKeepsTheLastState) {
  TargetMemory memory(scene::target());
  EXPECT_EQ(memory.update(scene::lost_observation(), odom_T_cam({})).state, TargetState::absent);
  EXPECT_EQ(memory.update(std::nullopt, odom_T_cam({})).state, TargetState::absent);
  const Pose2 pose{3.0, 0.0, 0.0};
  memory.update(scene::exact_observation(pose), odom_T_cam({}));
  const TargetEstimate moved = memory.update(std::nullopt, odom_T_cam({0.1, 0.0, 0.0}));
  EXPECT_EQ(moved.state, TargetState::visible);
  EXPECT_LT(moved.desired_T_current.translation().z(), 0.0);  // the camera is behind the goal camera
}

}  // namespace
