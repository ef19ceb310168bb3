#include "vsnav/control/robot_camera_jacobian.hpp"

#include <gtest/gtest.h>

#include "support/random.hpp"
#include "vsnav/control/unicycle.hpp"
#include "vsnav/geometry/se3.hpp"

namespace vsnav::control {
namespace {

// The camera twist produced by the robot input (υ, ω), by central differences of the exact unicycle motion:
// the camera's displacement over ±h, expressed in the camera frame at the start.
Twist numeric_camera_twist(const Eigen::Isometry3d& robot_T_frame, const geometry::UnicycleVelocity& u) {
  const double h = 1e-6;
  const geometry::Pose2 start{0.4, -1.2, 0.7};
  const Eigen::Isometry3d world_T_frame = geometry::to_isometry3(start) * robot_T_frame;
  const auto frame_after = [&](double dt) {
    return world_T_frame.inverse() * geometry::to_isometry3(integrate_unicycle(start, u, dt)) * robot_T_frame;
  };
  const Eigen::Isometry3d forward = frame_after(h);
  // The same command reversed is the motion over −h.
  const geometry::UnicycleVelocity reverse{-u.linear, -u.angular};
  const Eigen::Isometry3d back =
      world_T_frame.inverse() * geometry::to_isometry3(integrate_unicycle(start, reverse, h)) * robot_T_frame;
  Twist twist;
  twist << (forward.translation() - back.translation()) / (2.0 * h),
      (geometry::theta_u(forward.linear()) - geometry::theta_u(back.linear())) / (2.0 * h);
  return twist;
}

TEST(RobotCameraJacobian, LevelCameraHasTheThesisClosedForm) {
  const double tx = 0.25;
  const double ty = -0.06;
  const RobotCameraJacobian J = robot_camera_jacobian(geometry::robot_T_cam(tx, ty, 1.1));
  RobotCameraJacobian expected;
  expected.col(0) << 0, 0, 1, 0, 0, 0;
  expected.col(1) << -tx, 0, -ty, 0, -1, 0;  // THESIS §6
  EXPECT_LT((J - expected).norm(), 1e-15);
}

TEST(RobotCameraJacobian, SphereFrameOfSection8HasEquation338) {
  // The modified sphere frame has the robot's axes (x forward, y left, z up).
  const double tx = 0.3;
  const double ty = 0.1;
  const Eigen::Isometry3d robot_T_sphere = geometry::make_isometry(Eigen::Matrix3d::Identity(), {tx, ty, 0.9});
  RobotCameraJacobian expected;
  expected.col(0) << 1, 0, 0, 0, 0, 0;
  expected.col(1) << -ty, tx, 0, 0, 0, 1;
  EXPECT_LT((robot_camera_jacobian(robot_T_sphere) - expected).norm(), 1e-15);
}

TEST(RobotCameraJacobian, MatchesFiniteDifferencesForAnyMounting) {
  testutil::Rng rng(3);
  for (int i = 0; i < testutil::property_cases(100); ++i) {
    SCOPED_TRACE(i);
    const Eigen::Isometry3d robot_T_frame = geometry::make_isometry(
        testutil::random_rotation(rng), {testutil::uniform(rng, -0.5, 0.5), testutil::uniform(rng, -0.5, 0.5),
                                         testutil::uniform(rng, 0.0, 1.5)});
    const RobotCameraJacobian J = robot_camera_jacobian(robot_T_frame);
    EXPECT_LT((numeric_camera_twist(robot_T_frame, {1.0, 0.0}) - J.col(0)).norm(), 1e-6);
    EXPECT_LT((numeric_camera_twist(robot_T_frame, {0.0, 1.0}) - J.col(1)).norm(), 1e-6);
  }
}

}  // namespace
}  // namespace vsnav::control
