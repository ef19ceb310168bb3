#include "vsnav/control/heading_controller.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "support/random.hpp"
#include "vsnav/control/unicycle.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/se3.hpp"

namespace vsnav::control {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(HeadingController, TurnsTowardsATargetOnTheRight) {
  const HeadingCommand c = heading_command({0.3, 0.0, 1.0}, {});
  EXPECT_NEAR(c.bearing, std::atan(0.3), 1e-15);
  EXPECT_NEAR(c.angular, -0.5 * std::atan(0.3), 1e-15);
  EXPECT_FALSE(c.finished);
}

TEST(HeadingController, EndsWhenTheCentreIsWithinTheThreshold) {
  const HeadingCommand c = heading_command({0.015, 0.2, 1.0}, {});
  EXPECT_TRUE(c.finished);
  EXPECT_EQ(c.angular, 0.0);
  EXPECT_FALSE(heading_command({-0.025, 0.0, 1.0}, {}).finished);
}

TEST(HeadingController, AVirtualTargetBehindTheCameraIsNeverFinished) {
  const HeadingCommand c = heading_command({0.001, 0.0, -1.0}, {});
  EXPECT_FALSE(c.finished);
  EXPECT_NEAR(std::abs(c.bearing), geometry::pi, 0.01);
}

TEST(HeadingController, DrivesAnArcSlowerTheFartherTheTargetIsBehindAndTurnsOnTheSpotForOneRightBehind) {
  HeadingControllerParams params;
  params.forward_speed = 0.2;
  const HeadingCommand ahead = heading_command({std::tan(0.5), 0.0, 1.0}, params);
  EXPECT_NEAR(ahead.linear, params.forward_speed * 0.5 * (1.0 + std::cos(0.5)), 1e-12);
  EXPECT_NEAR(ahead.angular, -params.gain * 0.5, 1e-12);
  EXPECT_NEAR(heading_command({1.0, 0.0, 0.0}, params).linear, 0.5 * params.forward_speed, 1e-12);  // abeam
  const HeadingCommand behind = heading_command({-1.0, 0.0, -1.0}, params);  // 135° to the left
  EXPECT_NEAR(behind.linear, params.forward_speed * 0.5 * (1.0 - std::sqrt(0.5)), 1e-12);
  EXPECT_GT(behind.angular, 0.0);
  EXPECT_NEAR(heading_command({0.0, 0.0, -1.0}, params).linear, 0.0, 1e-12);  // right behind
  EXPECT_EQ(heading_command({0.01, 0.0, 1.0}, params).linear, 0.0);           // in front: the turn is over
  EXPECT_EQ(heading_command({std::tan(0.5), 0.0, 1.0}, {}).linear, 0.0);      // the thesis's turn on the spot
}

// The robot at `pose` driven by heading_command with `params`: whether the target is in front within 40 s.
bool brings_in_front(geometry::Pose2 pose, const Eigen::Vector3d& world_target, const HeadingControllerParams& params,
                     const Eigen::Isometry3d& robot_T_cam) {
  for (int step = 0; step < 400; ++step) {
    const Eigen::Vector3d cam_target = (geometry::to_isometry3(pose) * robot_T_cam).inverse() * world_target;
    const HeadingCommand c = heading_command(cam_target, params);
    if (c.finished) {
      return true;
    }
    pose = integrate_unicycle(pose, {c.linear, c.angular}, 0.1);
  }
  return false;
}

TEST(HeadingController, TurningOnTheSpotOrOnAnArcBringsAnyTargetInFront) {
  testutil::Rng rng(2);
  HeadingControllerParams on_an_arc;
  on_an_arc.forward_speed = 0.2;
  const Eigen::Isometry3d robot_T_cam = geometry::robot_T_cam(0.2, 0.0, 1.0);
  for (int i = 0; i < testutil::property_cases(100); ++i) {
    SCOPED_TRACE(i);
    Eigen::Vector3d world_target;
    do {  // at least 1 m away, well outside the 0.2 m circle the camera sweeps
      world_target = {testutil::uniform(rng, -5, 5), testutil::uniform(rng, -5, 5), 1.0};
    } while (world_target.head<2>().norm() < 1.0);
    const geometry::Pose2 pose{0.0, 0.0, testutil::uniform(rng, -geometry::pi, geometry::pi)};
    EXPECT_TRUE(brings_in_front(pose, world_target, {}, robot_T_cam)) << "on the spot";
    EXPECT_TRUE(brings_in_front(pose, world_target, on_an_arc, robot_T_cam)) << "on an arc";
  }
}

TEST(HeadingController, BadParametersAndInputsAreRejected) {
  EXPECT_THAT([] { heading_command({0, 0, 1}, {0.5, 0.0}); },
              ThrowsMessage<ConfigError>(HasSubstr("heading_controller.termination_threshold: must be > 0")));
  HeadingControllerParams backwards;
  backwards.forward_speed = -0.1;
  EXPECT_THAT([&] { heading_command({0, 0, 1}, backwards); },
              ThrowsMessage<ConfigError>(HasSubstr("heading_controller.forward_speed: must be >= 0")));
  EXPECT_THAT([] { heading_command({0, 1, 0}, {}); }, ThrowsMessage<InputError>(HasSubstr("vertical axis")));
}

}  // namespace
}  // namespace vsnav::control
