#include "vsnav/geometry/se3.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/random.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::geometry {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using vsnav::testutil::Rng;

TEST(Se3, ThetaURoundTripsForEveryAngleUpToPi) {
  Rng rng(1);
  for (int i = 0; i < vsnav::testutil::property_cases(); ++i) {
    const Eigen::Vector3d axis = vsnav::testutil::random_unit_vector(rng);
    // Include angles within 1e-6 of π, where the textbook formula loses the axis.
    const double angle = i % 10 == 0 ? pi - vsnav::testutil::uniform(rng, 0.0, 1e-6) : vsnav::testutil::uniform(rng, 0.0, pi);
    const Eigen::Vector3d expected = angle * axis;
    const Eigen::Vector3d tu = theta_u(rotation_from_theta_u(expected));
    // Near π the axis is defined only up to sign: compare the rotations, and the angle.
    EXPECT_NEAR(tu.norm(), angle, 1e-9);
    EXPECT_LT((rotation_from_theta_u(tu) - rotation_from_theta_u(expected)).norm(), 1e-9);
    if (angle < pi - 1e-3) {
      EXPECT_LT((tu - expected).norm(), 1e-9);
    }
  }
}

TEST(Se3, ThetaURejectsAMatrixThatIsNotARotation) {
  EXPECT_THAT([] { theta_u(2.0 * Eigen::Matrix3d::Identity()); }, ThrowsMessage<InputError>(HasSubstr("rotation matrix")));
  EXPECT_THAT([] { theta_u(-Eigen::Matrix3d::Identity()); }, ThrowsMessage<InputError>(HasSubstr("det R = +1")));
}

TEST(Se3, RotationAboutAnAxisTurnsCounterClockwise) {
  const Eigen::Vector3d x_turned = rotation_about(Eigen::Vector3d(0, 0, 5), pi / 2.0) * Eigen::Vector3d::UnitX();
  EXPECT_LT((x_turned - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_LT((rotation_z(0.7) - rotation_about(Eigen::Vector3d::UnitZ(), 0.7)).norm(), 1e-15);
  EXPECT_THAT([] { rotation_about(Eigen::Vector3d::Zero(), 1.0); }, ThrowsMessage<InputError>(HasSubstr("zero vector")));
}

TEST(Se3, SkewMatrixIsTheCrossProduct) {
  Rng rng(2);
  const Eigen::Vector3d a = vsnav::testutil::random_unit_vector(rng);
  const Eigen::Vector3d b = vsnav::testutil::random_unit_vector(rng);
  EXPECT_LT((skew(a) * b - a.cross(b)).norm(), 1e-15);
}

TEST(Se3, LevelCameraLooksForwardWithImageXToTheRight) {
  const Eigen::Isometry3d robot_T_camera = robot_T_cam(0.1, 0.05, 0.9);
  const Eigen::Matrix3d R = robot_T_camera.linear();
  EXPECT_LT((R.col(2) - Eigen::Vector3d::UnitX()).norm(), 1e-15);   // optical axis = robot forward
  EXPECT_LT((R.col(0) + Eigen::Vector3d::UnitY()).norm(), 1e-15);   // image x = robot right
  EXPECT_LT((R.col(1) + Eigen::Vector3d::UnitZ()).norm(), 1e-15);   // image y = down
  EXPECT_LT((robot_T_camera.translation() - Eigen::Vector3d(0.1, 0.05, 0.9)).norm(), 1e-15);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
}

TEST(Se3, TiltedCameraLooksDownTowardsTheFloor) {
  const double tilt = deg_to_rad(10.0);
  const Eigen::Vector3d axis = robot_T_cam(0.0, 0.0, 1.0, tilt).linear().col(2);
  EXPECT_NEAR(axis.x(), std::cos(tilt), 1e-15);
  EXPECT_NEAR(axis.z(), -std::sin(tilt), 1e-15);
  EXPECT_NEAR(axis.y(), 0.0, 1e-15);
}

}  // namespace
}  // namespace vsnav::geometry
