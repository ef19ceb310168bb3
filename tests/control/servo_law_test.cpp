#include "vsnav/control/servo_law.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <set>

#include "support/random.hpp"
#include "vsnav/control/goal_reaching.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/se3.hpp"

namespace vsnav::control {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using geometry::Pose2;

// A poster (0.558 m × 0.735 m, THESIS §1) on a wall 1 m in front of the goal camera, its centre at the
// camera's height; the goal is the robot at the origin heading +x.
struct PosterScene {
  Eigen::Isometry3d robot_T_cam = geometry::robot_T_cam(0.2, 0.0, 1.0);
  std::array<Eigen::Vector3d, 4> world_corners{Eigen::Vector3d{1.2, 0.279, 1.3675}, {1.2, -0.279, 1.3675},
                                               {1.2, -0.279, 0.6325}, {1.2, 0.279, 0.6325}};

  ServoInput observe(const Pose2& world_T_robot) const {
    const Eigen::Isometry3d world_T_current = geometry::to_isometry3(world_T_robot) * robot_T_cam;
    const Eigen::Isometry3d world_T_desired = robot_T_cam;
    ServoInput input;
    for (const Eigen::Vector3d& corner : world_corners) {
      const Eigen::Vector3d current = world_T_current.inverse() * corner;
      const Eigen::Vector3d desired = world_T_desired.inverse() * corner;
      input.points.push_back({.current = (current / current.z()).head<2>(),
                              .desired = (desired / desired.z()).head<2>(),
                              .current_depth = current.z(),
                              .desired_depth = desired.z()});
    }
    input.desired_T_current = world_T_desired.inverse() * world_T_current;
    return input;
  }
};

struct RunResult {
  Pose2 final_pose;
  double first_error = 0.0;
  double last_error = 0.0;
  bool reached = false;
};

// Runs `law` until its own stop criterion or ErrorGrowthStop on `stop_error` (the image error for the
// image-based laws, the law's error otherwise); first/last error are those of the law.
RunResult run(const ServoLaw& law, Pose2 pose, bool stop_on_image_error, int max_steps = 1500) {
  const PosterScene scene;
  ErrorGrowthStop stop;
  RunResult result;
  for (int step = 0; step < max_steps; ++step) {
    const ServoInput input = scene.observe(pose);
    const ServoOutput output = law.compute(input);
    if (step == 0) {
      result.first_error = output.error_norm;
    }
    result.last_error = output.error_norm;
    if (output.at_goal || stop.update(stop_on_image_error ? image_point_error(input) : output.error_norm)) {
      result.reached = output.at_goal;
      break;
    }
    pose = integrate_unicycle(pose, output.command, 0.1);
  }
  result.final_pose = pose;
  return result;
}

Pose2 random_start(testutil::Rng& rng) {
  return {-testutil::uniform(rng, 1.5, 5.0), testutil::uniform(rng, -1.5, 1.5),
          geometry::deg_to_rad(testutil::uniform(rng, -30.0, 30.0))};
}

TEST(ServoLaw, EveryNameMakesTheLawOfThatName) {
  for (const std::string& name : servo_law_names()) {
    EXPECT_EQ(make_servo_law(name, {}, PosterScene{}.robot_T_cam)->name(), name);
  }
}

TEST(ServoLaw, EachLawSaysWhatItNeedsAndHowItStops) {
  const std::set<std::string> pose_only{"pbvs", "goal-reaching"};
  const std::set<std::string> own_stop{"goal-reaching"};
  const std::set<std::string> point_error_stop{"ijp", "ijpu", "ijc", "ijcu"};
  for (const std::string& name : servo_law_names()) {
    SCOPED_TRACE(name);
    const auto law = make_servo_law(name, {}, PosterScene{}.robot_T_cam);
    EXPECT_EQ(law->needs_image_points(), !pose_only.contains(name));
    EXPECT_EQ(law->has_own_stop(), own_stop.contains(name));
    EXPECT_EQ(law->stops_on_point_error(), point_error_stop.contains(name));
  }
}

TEST(ServoLaw, UnknownNameListsTheKnownOnes) {
  EXPECT_THAT([] { make_servo_law("ibvs", {}, Eigen::Isometry3d::Identity()); },
              ThrowsMessage<ConfigError>(HasSubstr("unknown servo law 'ibvs' (allowed: ijp, ijpu, ijc, ijcu, pbvs, 2.5d, "
                                                   "sibvs, sibvs-scaled-error, sibvs-scaled-velocity, goal-reaching)")));
}

TEST(ServoLaw, BadParametersNameTheField) {
  ServoLawParams params;
  params.gain = 0.0;
  EXPECT_THAT([&] { make_servo_law("ijp", params, Eigen::Isometry3d::Identity()); },
              ThrowsMessage<ConfigError>(HasSubstr("servo.gain: must be > 0")));
  params = {};
  params.spherical.lambda_phi = 0.0;
  EXPECT_THAT([&] { make_servo_law("sibvs-scaled-error", params, Eigen::Isometry3d::Identity()); },
              ThrowsMessage<ConfigError>(HasSubstr("servo.spherical.lambda_phi: must be > 0")));
  params = {};
  params.goal.position_tolerance = -0.01;
  EXPECT_THAT([&] { make_servo_law("goal-reaching", params, Eigen::Isometry3d::Identity()); },
              ThrowsMessage<ConfigError>(HasSubstr("servo.goal.position_tolerance: must be > 0")));
}

TEST(ServoLaw, APointWithoutTheDepthALawNeedsIsRejected) {
  const auto law = make_servo_law("ijp", {}, PosterScene{}.robot_T_cam);
  ServoInput input = PosterScene{}.observe({-2.0, 0.0, 0.0});
  input.points[3].current_depth.reset();
  EXPECT_THAT([&] { law->compute(input); }, ThrowsMessage<InputError>(HasSubstr("ijp: point 3 has no current depth")));
  input.points[3].current_depth = -1.0;
  EXPECT_THAT([&] { law->compute(input); }, ThrowsMessage<InputError>(HasSubstr("current depth must be > 0")));
  // IJPU assumes one depth for every point, and 2½-D needs the desired ones too.
  input.points[3].current_depth.reset();
  EXPECT_NO_THROW(make_servo_law("ijpu", {}, PosterScene{}.robot_T_cam)->compute(input));
  input = PosterScene{}.observe({-2.0, 0.0, 0.0});
  input.points[0].desired_depth.reset();
  EXPECT_THAT([&] { make_servo_law("2.5d", {}, PosterScene{}.robot_T_cam)->compute(input); },
              ThrowsMessage<InputError>(HasSubstr("point 0 has no desired depth")));
}

TEST(ServoLaw, ImageBasedLawsShrinkTheImageErrorFromRandomStarts) {
  testutil::Rng rng(41);
  for (const char* name : {"ijp", "ijpu", "ijc", "ijcu"}) {
    for (const auto mode : {LinearVelocityMode::constant, LinearVelocityMode::profile}) {
      ServoLawParams params;
      params.linear_velocity_mode = mode;
      const auto law = make_servo_law(name, params, PosterScene{}.robot_T_cam);
      for (int i = 0; i < testutil::property_cases(10); ++i) {
        SCOPED_TRACE(std::string(name) + " start " + std::to_string(i));
        const Pose2 start = random_start(rng);
        const RunResult result = run(*law, start, true);
        // Driven forward by υ these laws cannot null the error (nonholonomy; IJPU and IJCU also assume the
        // wrong depth): they end closer, past their closest approach, with a lateral residual.
        EXPECT_LT(result.last_error, result.first_error);
        EXPECT_LT(std::hypot(result.final_pose.x, result.final_pose.y), std::hypot(start.x, start.y));
      }
    }
  }
}

TEST(ServoLaw, SphericalLawsShrinkTheImageErrorFromRandomStarts) {
  testutil::Rng rng(45);
  for (const char* name : {"sibvs", "sibvs-scaled-error", "sibvs-scaled-velocity"}) {
    const auto law = make_servo_law(name, {}, PosterScene{}.robot_T_cam);
    for (int i = 0; i < testutil::property_cases(10); ++i) {
      SCOPED_TRACE(std::string(name) + " start " + std::to_string(i));
      const Pose2 start = random_start(rng);
      const RunResult result = run(*law, start, true, 3000);
      EXPECT_LT(result.last_error, result.first_error);
      EXPECT_LT(std::hypot(result.final_pose.x, result.final_pose.y), std::hypot(start.x, start.y));
    }
  }
}

TEST(ServoLaw, SphericalLawOnTheAxisDrivesStraightToTheGoal) {
  // Started on the goal's axis and facing the poster, the features only move along the sphere's meridians
  // and equator symmetrically: the law must not turn and must stop at the goal, past which the error grows.
  const auto law = make_servo_law("sibvs", {}, PosterScene{}.robot_T_cam);
  const RunResult result = run(*law, {-2.0, 0.0, 0.0}, true);
  EXPECT_NEAR(result.final_pose.y, 0.0, 1e-9);
  EXPECT_NEAR(result.final_pose.theta, 0.0, 1e-9);
  // ErrorGrowthStop ends it once the error has grown for 3 ticks past its minimum at the goal: 3–4 steps of
  // υ·T_s = 3 cm beyond it.
  EXPECT_GE(result.final_pose.x, 0.0);
  EXPECT_LE(result.final_pose.x, 4 * 0.03 + 1e-9);
}

TEST(ServoLaw, PoseBasedLawsShrinkThePoseError) {
  testutil::Rng rng(42);
  for (const char* name : {"pbvs", "2.5d"}) {
    const auto law = make_servo_law(name, {}, PosterScene{}.robot_T_cam);
    for (int i = 0; i < testutil::property_cases(10); ++i) {
      SCOPED_TRACE(std::string(name) + " start " + std::to_string(i));
      const RunResult result = run(*law, random_start(rng), false);
      EXPECT_LT(result.last_error, 0.5 * result.first_error);  // the law's (t, θu) or 2½-D error
    }
  }
}

TEST(ServoLaw, PoseBasedLawsRespectTheirVelocityBounds) {
  testutil::Rng rng(44);
  ServoLawParams params;
  params.gain = 2.0;  // strong enough that the raw commands exceed the bounds
  params.goal.distance_gain = 2.0;
  for (const char* name : {"pbvs", "2.5d", "goal-reaching"}) {
    const auto law = make_servo_law(name, params, PosterScene{}.robot_T_cam);
    for (int i = 0; i < testutil::property_cases(100); ++i) {
      SCOPED_TRACE(std::string(name) + " " + std::to_string(i));
      const ServoOutput output = law->compute(PosterScene{}.observe(random_start(rng)));
      EXPECT_LE(std::abs(output.command.linear), params.max_linear_velocity + 1e-12);
      EXPECT_LE(std::abs(output.command.angular), params.max_angular_velocity + 1e-12);
    }
  }
}

TEST(GoalReaching, EndsAtTheDesiredPoseFromRandomStarts) {
  testutil::Rng rng(43);
  const auto law = make_servo_law("goal-reaching", {}, PosterScene{}.robot_T_cam);
  for (int i = 0; i < testutil::property_cases(30); ++i) {
    SCOPED_TRACE(i);
    const RunResult result = run(*law, random_start(rng), false, 3000);
    EXPECT_TRUE(result.reached);
    EXPECT_LT(std::hypot(result.final_pose.x, result.final_pose.y), 0.012);  // stop at 1 cm + one step's motion
    EXPECT_LT(std::abs(result.final_pose.theta), geometry::deg_to_rad(0.5));
  }
}

TEST(GoalReaching, RobotPoseFromTheCameraPoseUndoesTheMounting) {
  const Eigen::Isometry3d robot_T_cam = geometry::robot_T_cam(0.2, 0.05, 1.0);
  const Pose2 goal_T_robot{-1.5, 0.4, 0.3};
  const Eigen::Isometry3d desired_T_current =
      robot_T_cam.inverse() * geometry::to_isometry3(goal_T_robot) * robot_T_cam;
  const Pose2 recovered = goal_T_robot_from_camera(desired_T_current, robot_T_cam);
  EXPECT_NEAR(recovered.x, -1.5, 1e-12);
  EXPECT_NEAR(recovered.y, 0.4, 1e-12);
  EXPECT_NEAR(recovered.theta, 0.3, 1e-12);
}

TEST(GoalReaching, DrivesTowardsAGoalAheadAndStopsThere) {
  const ServoOutput ahead = goal_reaching_command({-2.0, 0.0, 0.0}, {});
  EXPECT_NEAR(ahead.command.linear, 0.3, 1e-12);  // γ e = 0.6 m/s, bounded to 0.3
  EXPECT_NEAR(ahead.command.angular, 0.0, 1e-12);
  const ServoOutput there = goal_reaching_command({0.003, 0.002, 0.001}, {});
  EXPECT_TRUE(there.at_goal);
  EXPECT_EQ(there.command.linear, 0.0);
}

TEST(ErrorGrowthStop, StopsAfterTheErrorGrowsForSomeTicks) {
  ErrorGrowthStop stop(2);
  EXPECT_FALSE(stop.update(1.0));
  EXPECT_FALSE(stop.update(1.1));  // growing before any decrease: the robot is still turning
  EXPECT_FALSE(stop.update(1.2));
  EXPECT_FALSE(stop.update(0.8));
  EXPECT_FALSE(stop.update(0.9));
  EXPECT_FALSE(stop.update(0.7));  // a single rise is noise
  EXPECT_FALSE(stop.update(0.75));
  EXPECT_TRUE(stop.update(0.8));
  EXPECT_THAT([] { ErrorGrowthStop(0); }, ThrowsMessage<ConfigError>(HasSubstr("servo.growth_ticks: must be >= 1")));
}

}  // namespace
}  // namespace vsnav::control
