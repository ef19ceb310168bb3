#include "vsnav/control/spherical_switching.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "support/random.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/se3.hpp"

namespace vsnav::control {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using geometry::Pose2;

// THESIS Appendix C's target, a 2 m square, hung 2.5 m in front of the goal camera and centred at its height;
// the goal is the robot at the origin heading +x, its camera 0.2 m ahead of the axle and 1 m high.
struct SquareTargetScene {
  Eigen::Isometry3d robot_T_cam = geometry::robot_T_cam(0.2, 0.0, 1.0);
  std::vector<Eigen::Vector3d> world_points{{2.7, 1.0, 2.0}, {2.7, -1.0, 2.0}, {2.7, -1.0, 0.0}, {2.7, 1.0, 0.0}};

  SphericalServoInput observe(const Pose2& world_T_robot) const {
    const Eigen::Isometry3d world_T_current = geometry::to_isometry3(world_T_robot) * robot_T_cam;
    const Eigen::Isometry3d& world_T_desired = robot_T_cam;
    SphericalServoInput input;
    for (const Eigen::Vector3d& point : world_points) {
      const Eigen::Vector3d current = world_T_current.inverse() * point;
      const Eigen::Vector3d desired = world_T_desired.inverse() * point;
      input.current_bearings.push_back(current.normalized());
      input.current_distances.push_back(current.norm());
      input.desired_bearings.push_back(desired.normalized());
      input.desired_distances.push_back(desired.norm());
    }
    input.desired_T_current = world_T_desired.inverse() * world_T_current;
    return input;
  }
};

struct SwitchingRun {
  Pose2 final_pose;
  bool reached = false;
  std::vector<SwitchingStep> steps;  // in the order they ran
  SwitchingStep final_step = SwitchingStep::face_axis;
};

SwitchingRun run(const SquareTargetScene& scene, Pose2 pose, int max_steps = 6000) {
  SphericalSwitchingServo servo({}, scene.robot_T_cam);
  SwitchingRun result;
  for (int k = 0; k < max_steps; ++k) {
    const SwitchingOutput output = servo.compute(scene.observe(pose));
    if (result.steps.empty() || result.steps.back() != output.step) {
      result.steps.push_back(output.step);
    }
    if (output.at_goal) {
      result.reached = true;
      break;
    }
    pose = integrate_unicycle(pose, output.command, 0.1);
  }
  result.final_pose = pose;
  result.final_step = servo.step();
  return result;
}

void expect_at_goal(const SwitchingRun& result) {
  EXPECT_TRUE(result.reached);
  // The targets: within 2 cm and 1° of the desired pose.
  EXPECT_LT(std::hypot(result.final_pose.x, result.final_pose.y), 0.02);
  EXPECT_LT(std::abs(geometry::rad_to_deg(geometry::wrap_angle(result.final_pose.theta))), 1.0);
}

TEST(SphericalSwitching, EndsAtTheDesiredPoseFromTheThesisConfigurations) {
  // Appendix C's planar starts in the goal frame: (0, 8, 0) = 5.5 m behind on the axis; (2, 2.5, 0) = 2 m to
  // the side at the goal's depth, facing the target's plane (pure x translation) or turned 90° (§3.6.3.1);
  // (2, 8, 0) both offsets.
  const SquareTargetScene scene;
  for (const Pose2& start : {Pose2{-5.5, 0.0, 0.0}, Pose2{0.0, 2.0, 0.0}, Pose2{0.0, 2.0, -0.5 * geometry::pi},
                             Pose2{-5.5, 2.0, 0.0}}) {
    SCOPED_TRACE(testing::Message() << start.x << ", " << start.y << ", " << start.theta);
    expect_at_goal(run(scene, start));
  }
}

TEST(SphericalSwitching, EndsAtTheDesiredPoseFromRandomStarts) {
  const SquareTargetScene scene;
  testutil::Rng rng(2014);
  for (int i = 0; i < testutil::property_cases(30); ++i) {
    const Pose2 start{-testutil::uniform(rng, 0.5, 5.5), testutil::uniform(rng, -2.5, 2.5),
                      testutil::uniform(rng, -0.5 * geometry::pi, 0.5 * geometry::pi)};
    SCOPED_TRACE(testing::Message() << "start " << i << ": " << start.x << ", " << start.y << ", " << start.theta);
    expect_at_goal(run(scene, start));
  }
}

TEST(SphericalSwitching, RunsTheFourStepsInOrderFromAnOffsetStart) {
  const SwitchingRun result = run(SquareTargetScene{}, {-4.0, 1.5, 0.3});
  EXPECT_EQ(result.steps, (std::vector<SwitchingStep>{SwitchingStep::face_axis, SwitchingStep::reach_axis,
                                                      SwitchingStep::align_heading, SwitchingStep::approach_goal,
                                                      SwitchingStep::done}));
  EXPECT_EQ(result.final_step, SwitchingStep::done);
}

TEST(SphericalSwitching, StartOnTheAxisBehindTheGoalSkipsTheFirstTwoSteps) {
  const SwitchingRun result = run(SquareTargetScene{}, {-3.0, 0.0, 0.2});
  EXPECT_EQ(result.steps.front(), SwitchingStep::align_heading);
  expect_at_goal(result);
}

TEST(SphericalSwitching, NonSymmetricTargetIsMadeSymmetricVirtually) {
  // Arbitrary points of the same vertical plane (as in THESIS Fig. 3.22): the virtual symmetric points make the
  // scheme independent of where the real points are.
  SquareTargetScene scene;
  scene.world_points = {{2.7, -2.0, 0.0}, {2.7, -1.0, 3.0}, {2.7, 2.0, 2.0}, {2.7, 1.0, 0.0}};
  expect_at_goal(run(scene, {-4.0, -1.0, 0.4}));
}

TEST(SphericalSwitching, TargetBehindTheCameraAtTheStartIsStillServoed) {
  // Heading away from the target: a perspective image has no view of it, the sphere does.
  expect_at_goal(run(SquareTargetScene{}, {-3.0, 1.0, 0.9 * geometry::pi}));
}

TEST(SphericalSwitching, BadParametersAndMountingsAreConfigErrors) {
  SphericalSwitchingParams params;
  params.skip_cone = 2.0;
  EXPECT_THAT([&] { SphericalSwitchingServo(params, SquareTargetScene{}.robot_T_cam); },
              ThrowsMessage<ConfigError>(HasSubstr("switching.skip_cone: must be in [0, 1.5708) rad (got 2)")));
  params = {};
  params.rotation_gain = 0.0;
  EXPECT_THAT([&] { SphericalSwitchingServo(params, SquareTargetScene{}.robot_T_cam); },
              ThrowsMessage<ConfigError>(HasSubstr("switching.rotation_gain: must be > 0")));
  EXPECT_THAT([] { SphericalSwitchingServo({}, geometry::robot_T_cam(0.2, 0.0, 1.0, 0.3)); },
              ThrowsMessage<ConfigError>(HasSubstr("level camera")));
}

TEST(SphericalSwitching, StepNamesAndNumbersFollowTheThesis) {
  EXPECT_EQ(switching_step_name(SwitchingStep::face_axis), "face-axis");
  EXPECT_EQ(switching_step_number(SwitchingStep::face_axis), 1);
  EXPECT_EQ(switching_step_number(SwitchingStep::approach_goal), 4);
  EXPECT_EQ(switching_step_name(SwitchingStep::done), "done");
}

}  // namespace
}  // namespace vsnav::control
