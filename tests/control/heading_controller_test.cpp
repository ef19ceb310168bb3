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

TEST(HeadingController, TurningOnTheSpotBringsAnyTargetInFront) {
  testutil::Rng rng(2);
  const Eigen::Isometry3d robot_T_cam = geometry::robot_T_cam(0.2, 0.0, 1.0);
  for (int i = 0; i < testutil::property_cases(100); ++i) {
    SCOPED_TRACE(i);
    Eigen::Vector3d world_target;
    do {  // at least 1 m away, well outside the 0.2 m circle the camera sweeps
      world_target = {testutil::uniform(rng, -5, 5), testutil::uniform(rng, -5, 5), 1.0};
    } while (world_target.head<2>().norm() < 1.0);
    geometry::Pose2 pose{0.0, 0.0, testutil::uniform(rng, -geometry::pi, geometry::pi)};
    bool finished = false;
    for (int step = 0; step < 400 && !finished; ++step) {
      const Eigen::Vector3d cam_target =
          (geometry::to_isometry3(pose) * robot_T_cam).inverse() * world_target;
      const HeadingCommand c = heading_command(cam_target, {});
      finished = c.finished;
      pose = integrate_unicycle(pose, {0.0, c.angular}, 0.1);
    }
    EXPECT_TRUE(finished);
  }
}

TEST(HeadingController, BadParametersAndInputsAreRejected) {
  EXPECT_THAT([] { heading_command({0, 0, 1}, {0.5, 0.0}); },
              ThrowsMessage<ConfigError>(HasSubstr("heading_controller.termination_threshold: must be > 0")));
  EXPECT_THAT([] { heading_command({0, 1, 0}, {}); }, ThrowsMessage<InputError>(HasSubstr("vertical axis")));
}

}  // namespace
}  // namespace vsnav::control
