#include "vsnav/navigation/spherical_goal_task.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "navigation_scene.hpp"
#include "support/random.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/se3.hpp"
#include "vsnav/navigation/navigator_config.hpp"
#include "vsnav/navigation/target_memory.hpp"

namespace {

namespace scene = vsnav::navigation::testscene;
using vsnav::geometry::Pose2;
using vsnav::navigation::FeatureModel;
using vsnav::navigation::SphericalGoalTask;
using vsnav::navigation::TargetEstimate;
using vsnav::navigation::TargetMemory;
using vsnav::navigation::TargetState;
using vsnav::testutil::uniform;

using scene::odom_T_cam;  // here the odometry frame is the world: exact odometry

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// The view of the scene's poster from a robot at `goal_T_robot` (goal frame), as the navigator builds it.
vsnav::control::SphericalServoInput view_from(const Pose2& goal_T_robot) {
  const Pose2 world_T_robot = scene::kGoal * goal_T_robot;
  const Eigen::Isometry3d desired_T_current = scene::world_T_cam(scene::kGoal).inverse() * scene::world_T_cam(world_T_robot);
  return vsnav::navigation::spherical_target_view(scene::cam_corners(world_T_robot), scene::cam_corners(scene::kGoal),
                                                  desired_T_current);
}

SphericalGoalTask switching_task() {
  return SphericalGoalTask(vsnav::navigation::kSwitchingLawName, {}, {}, scene::kRobotTCam);
}

TEST(FeatureModel, NamesRoundTripAndAnUnknownOneIsRefusedNamingBoth) {
  for (const FeatureModel model : {FeatureModel::perspective, FeatureModel::spherical}) {
    EXPECT_EQ(vsnav::navigation::feature_model_from_name(to_string(model)), model);
  }
  try {
    vsnav::navigation::feature_model_from_name("fisheye", "navigator.servo.features");
    FAIL() << "fisheye was accepted";
  } catch (const vsnav::ConfigError& error) {
    EXPECT_THAT(error.what(), ::testing::HasSubstr("navigator.servo.features"));
    EXPECT_THAT(error.what(), ::testing::HasSubstr("perspective or spherical"));
  }
}

TEST(SphericalFeaturesConfig, DefaultsToPerspectiveAndIsSetByKey) {
  vsnav::navigation::NavigatorConfig config;
  EXPECT_EQ(config.servo.features, FeatureModel::perspective);
  vsnav::navigation::set_parameter(config, "navigator.servo.law", "sibvs-switching");
  vsnav::navigation::set_parameter(config, "servo.features", "spherical");
  vsnav::navigation::set_parameter(config, "servo.switching.rotation_gain", "0.8");
  EXPECT_NO_THROW(vsnav::navigation::validate(config));
  EXPECT_EQ(config.servo.features, FeatureModel::spherical);
  EXPECT_DOUBLE_EQ(config.servo.switching.rotation_gain, 0.8);
}

TEST(SphericalFeaturesConfig, SphericalFeaturesWithAPerspectiveOrPoseLawAreRefused) {
  for (const char* law : {"goal-reaching", "ijp", "pbvs"}) {
    vsnav::navigation::NavigatorConfig config;
    config.servo.law = law;
    config.servo.features = FeatureModel::spherical;
    try {
      vsnav::navigation::validate(config);
      FAIL() << law << " was accepted with spherical features";
    } catch (const vsnav::ConfigError& error) {
      EXPECT_THAT(error.what(), ::testing::HasSubstr("navigator.servo.features"));
      EXPECT_THAT(error.what(), ::testing::HasSubstr("sibvs-switching"));
    }
  }
}

TEST(SphericalFeaturesConfig, SwitchingParametersOutOfRangeNameTheirKey) {
  vsnav::navigation::NavigatorConfig config;
  config.servo.law = "sibvs-switching";
  config.servo.switching.translation_gain = -1.0;
  EXPECT_THROW(
      {
        try {
          vsnav::navigation::validate(config);
        } catch (const vsnav::ConfigError& error) {
          EXPECT_THAT(error.what(), ::testing::HasSubstr("navigator.servo.switching.translation_gain"));
          throw;
        }
      },
      vsnav::ConfigError);
  config.servo.switching.translation_gain = 0.5;
  config.servo.switching_replan_offset = 0.0;
  EXPECT_THROW(vsnav::navigation::validate(config), vsnav::ConfigError);
}

TEST(LiftToSphere, APixelLiftsToTheBearingOfItsPoint) {
  const vsnav::geometry::PinholeCamera camera = scene::camera();
  vsnav::testutil::Rng rng(3);
  for (int trial = 0; trial < vsnav::testutil::property_cases(200); ++trial) {
    SCOPED_TRACE(trial);
    std::array<Eigen::Vector3d, 4> points;
    vsnav::vision::Quad pixels;
    for (std::size_t i = 0; i < 4; ++i) {
      points[i] = Eigen::Vector3d(uniform(rng, -2.0, 2.0), uniform(rng, -1.5, 1.5), uniform(rng, 0.2, 8.0));
      pixels[i] = *camera.project(points[i]);  // in front: always a pixel, inside the image or not
    }
    const std::array<Eigen::Vector3d, 4> bearings = vsnav::navigation::lift_to_sphere(pixels, camera);
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_NEAR(bearings[i].norm(), 1.0, 1e-12);
      EXPECT_LT(angle_between(bearings[i], points[i]), 1e-9);  // exact up to rounding
    }
  }
}

TEST(BearingsOf, APointAtTheCameraCentreHasNoBearing) {
  std::array<Eigen::Vector3d, 4> points{Eigen::Vector3d(0.0, 0.0, -2.0), Eigen::Vector3d(1.0, 0.0, 0.0),
                                        Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 3.0, 0.0)};
  EXPECT_THROW(vsnav::navigation::bearings_of(points), vsnav::InputError);
  points[2] = Eigen::Vector3d(0.0, 0.0, 5.0);
  const std::array<Eigen::Vector3d, 4> bearings = vsnav::navigation::bearings_of(points);
  EXPECT_NEAR((bearings[0] - Eigen::Vector3d(0.0, 0.0, -1.0)).norm(), 0.0, 1e-15);  // behind the camera
  EXPECT_NEAR((bearings[1] - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-15);         // in the image plane
}

// The property: while the target is lost its bearings come from the remembered plane and odometry,
// in front of the camera or behind it, and with exact odometry they are the true ones.
TEST(VirtualBearings, FollowTheTruthAfterOdometryInFrontOfAndBehindTheCamera) {
  vsnav::testutil::Rng rng(17);
  int behind = 0;
  for (int trial = 0; trial < vsnav::testutil::property_cases(100); ++trial) {
    SCOPED_TRACE(trial);
    vsnav::navigation::TargetMemoryParams params;
    params.model = vsnav::navigation::TargetModel::known_target;  // d* exact: the bearings' error is the method's
    TargetMemory memory(scene::target(true), params);
    const Pose2 seen{uniform(rng, 1.5, 4.5), uniform(rng, -0.8, 0.8), uniform(rng, -0.2, 0.2)};
    ASSERT_EQ(memory.update(scene::exact_observation(seen), odom_T_cam(seen)).state, TargetState::visible);
    // Lost, then anywhere in the room with any heading: facing away puts corners behind the image plane.
    const Pose2 now{uniform(rng, 0.5, 6.0), uniform(rng, -2.0, 2.0), uniform(rng, -3.14, 3.14)};
    const TargetEstimate estimate = memory.update(scene::lost_observation(), odom_T_cam(now));
    ASSERT_EQ(estimate.state, TargetState::estimated);
    const std::array<Eigen::Vector3d, 4> truth = scene::cam_corners(now);
    bool any_behind = false;
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_NEAR(estimate.bearings[i].norm(), 1.0, 1e-12);
      EXPECT_LT(angle_between(estimate.bearings[i], truth[i]), 1e-6);  // [rad] exact homographies and odometry
      any_behind = any_behind || truth[i].z() <= 0.0;
    }
    if (any_behind) {
      ++behind;
      EXPECT_FALSE(estimate.corners.has_value());  // no pixels for a corner behind the camera, but bearings
    }
  }
  EXPECT_GT(behind, 10);  // the property covered the case it exists for
}

// The thesis method (unknown plane): d* measured from odometry while the poster is seen, then the same property.
TEST(VirtualBearings, FollowTheTruthWithThePlaneDistanceMeasuredByOdometry) {
  vsnav::testutil::Rng rng(23);
  for (int trial = 0; trial < vsnav::testutil::property_cases(30); ++trial) {
    SCOPED_TRACE(trial);
    // Each view on its own: averaging the goal over views that d* rescales while it is being measured leaves
    // ~1 mrad, which is the filter's business (target_memory_test), not the bearings'.
    vsnav::navigation::TargetMemoryParams params;
    params.goal_filter_gain = 1.0;
    TargetMemory memory(scene::target(), params);
    Pose2 pose{uniform(rng, 1.5, 2.5), uniform(rng, -0.5, 0.5), uniform(rng, -0.2, 0.2)};
    const double omega = uniform(rng, -0.05, 0.05);
    for (int k = 0; k <= 20; ++k) {  // 0.6 m seen: longer than memory.min_baseline
      memory.update(scene::exact_observation(pose), odom_T_cam(pose));
      pose = vsnav::geometry::unicycle_motion(pose, 0.3, omega, 0.1);
    }
    ASSERT_TRUE(memory.plane_distance_measured());
    const Pose2 now{uniform(rng, 0.5, 6.0), uniform(rng, -2.0, 2.0), uniform(rng, -3.14, 3.14)};
    const TargetEstimate estimate = memory.update(scene::lost_observation(), odom_T_cam(now));
    ASSERT_EQ(estimate.state, TargetState::estimated);
    const std::array<Eigen::Vector3d, 4> truth = scene::cam_corners(now);
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_LT(angle_between(estimate.bearings[i], truth[i]), 1e-6);  // [rad] exact homographies and odometry
    }
  }
}

TEST(VirtualBearings, TheTrackedViewGivesTheLiftedPixels) {
  TargetMemory memory(scene::target());
  const Pose2 seen{2.0, -0.1, 0.07};
  const vsnav::navigation::TargetEstimate estimate = memory.update(scene::exact_observation(seen), odom_T_cam(seen));
  const std::array<Eigen::Vector3d, 4> lifted = vsnav::navigation::lift_to_sphere(*scene::pixels(seen), scene::camera());
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_LT(angle_between(estimate.bearings[i], lifted[i]), 1e-12);
  }
}

TEST(SphericalTargetView, CarriesBearingsAndDistancesOfBothViews) {
  const Pose2 goal_T_robot{-2.0, 0.5, 0.3};
  const vsnav::control::SphericalServoInput view = view_from(goal_T_robot);
  const std::array<Eigen::Vector3d, 4> current = scene::cam_corners(scene::kGoal * goal_T_robot);
  const std::array<Eigen::Vector3d, 4> desired = scene::cam_corners(scene::kGoal);
  ASSERT_EQ(view.current_bearings.size(), 4U);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR((view.current_bearings[i] * view.current_distances[i] - current[i]).norm(), 0.0, 1e-12);
    EXPECT_NEAR((view.desired_bearings[i] * view.desired_distances[i] - desired[i]).norm(), 0.0, 1e-12);
  }
}

TEST(SphericalGoalTask, RefusesALawThatIsNotOnSpherePoints) {
  try {
    SphericalGoalTask task("ijp", {}, {}, scene::kRobotTCam);
    FAIL() << "ijp was accepted";
  } catch (const vsnav::ConfigError& error) {
    EXPECT_THAT(error.what(), ::testing::HasSubstr("servo.law"));
    EXPECT_THAT(error.what(), ::testing::HasSubstr("sibvs-scaled-velocity"));
  }
}

TEST(SphericalGoalTask, OnlyTheSwitchingSchemeStopsOnItsOwn) {
  EXPECT_TRUE(switching_task().has_own_stop());
  for (const char* law : {"sibvs", "sibvs-scaled-error", "sibvs-scaled-velocity"}) {
    EXPECT_FALSE(SphericalGoalTask(law, {}, {}, scene::kRobotTCam).has_own_stop()) << law;
  }
}

TEST(SphericalGoalTask, TheConstantVelocityLawDrivesAtItsSpeedTowardsATargetBehindTheCamera) {
  SphericalGoalTask task("sibvs", {}, {}, scene::kRobotTCam);
  // The robot 3 m behind the goal facing away from the poster: every corner is behind the camera.
  const vsnav::control::SphericalServoInput view = view_from({-3.0, 0.4, 3.0});
  for (const Eigen::Vector3d& bearing : view.current_bearings) {
    ASSERT_LT(bearing.z(), 0.0);
  }
  const vsnav::control::ServoOutput output = task.compute(view);
  EXPECT_DOUBLE_EQ(output.command.linear, vsnav::control::ServoLawParams{}.linear_velocity);
  EXPECT_TRUE(std::isfinite(output.command.angular));
  EXPECT_GT(output.error_norm, 1.0);  // [rad] the features are far from their reference, yet defined
}

TEST(SphericalGoalTask, ACopyAdvancesWithoutTheOriginal) {
  SphericalGoalTask task = switching_task();
  task.compute(view_from({-3.0, -1.0, 0.0}));  // starts the scheme: face the axis
  ASSERT_EQ(task.switching_step(), vsnav::control::SwitchingStep::face_axis);
  SphericalGoalTask predicted = task;
  predicted.compute(view_from({-3.0, -1.0, 0.5 * std::numbers::pi}));  // facing the axis: on to step 2
  EXPECT_EQ(predicted.switching_step(), vsnav::control::SwitchingStep::reach_axis);
  EXPECT_EQ(task.switching_step(), vsnav::control::SwitchingStep::face_axis);
}

TEST(SphericalGoalTask, PlansAgainWhenTheApproachEndsBesideTheGoalOnly) {
  SphericalGoalTask task = switching_task();
  task.compute(view_from({-1.0, 0.0, 0.0}));  // on the axis behind the goal: straight to step 4
  ASSERT_EQ(task.switching_step(), vsnav::control::SwitchingStep::approach_goal);
  task.compute(view_from({-0.5, 0.05, 0.0}));  // 5 cm beside the axis, but far from the goal: go on
  EXPECT_EQ(task.switching_step(), vsnav::control::SwitchingStep::approach_goal);
  task.compute(view_from({-0.05, 0.01, 0.0}));  // near the goal within the replan offset: go on
  EXPECT_EQ(task.switching_step(), vsnav::control::SwitchingStep::approach_goal);
  const vsnav::control::ServoOutput output = task.compute(view_from({-0.05, 0.05, 0.0}));  // beside it: replan
  EXPECT_EQ(task.switching_step(), vsnav::control::SwitchingStep::face_axis);
  EXPECT_DOUBLE_EQ(output.command.linear, 0.0);  // step 1 turns on the spot ...
  EXPECT_LT(output.command.angular, 0.0);        // ... clockwise, to face the axis on its right
}

}  // namespace
