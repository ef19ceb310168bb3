#include "vsnav/control/spherical_features.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "support/random.hpp"
#include "vsnav/control/robot_camera_jacobian.hpp"
#include "vsnav/control/unicycle.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/se3.hpp"

namespace vsnav::control {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// (θ, φ) in the modified frame of a world point seen by the camera on the robot at `world_T_robot`.
Eigen::Vector2d features_at(const geometry::Pose2& world_T_robot, const Eigen::Isometry3d& robot_T_cam,
                            const Eigen::Vector3d& world_point) {
  const geometry::SphericalCamera sphere(geometry::SphereFrame::modified);
  const Eigen::Vector3d cam_point = (geometry::to_isometry3(world_T_robot) * robot_T_cam).inverse() * world_point;
  const geometry::SphericalPoint s = sphere.coordinates(sphere.project(cam_point));
  return {s.theta, s.phi};
}

TEST(SphericalFeatures, RobotJacobianOfEquation338PredictsTheFeatureRatesOfTheUnicycle) {
  // L (modified frame) times J = [J_υ J_ω] with J_ω = (−t_y, t_x, 0, 0, 0, 1) against central differences of
  // the exact unicycle motion, for cameras mounted anywhere on the robot (t_y of both signs).
  testutil::Rng rng(81);
  for (int i = 0; i < testutil::property_cases(200); ++i) {
    SCOPED_TRACE(i);
    const double tx = testutil::uniform(rng, -0.5, 0.5);
    const double ty = testutil::uniform(rng, -0.5, 0.5);
    const Eigen::Isometry3d robot_T_cam = geometry::robot_T_cam(tx, ty, testutil::uniform(rng, 0.2, 1.5));
    const geometry::Pose2 pose{testutil::uniform(rng, -2, 2), testutil::uniform(rng, -2, 2),
                               testutil::uniform(rng, -3, 3)};
    const Eigen::Vector3d point(testutil::uniform(rng, -4, 4), testutil::uniform(rng, -4, 4),
                                testutil::uniform(rng, 0, 2));
    SphericalServoInput input;
    const Eigen::Vector3d cam_point = (geometry::to_isometry3(pose) * robot_T_cam).inverse() * point;
    if (cam_point.norm() < 0.5) {
      continue;
    }
    input.current_bearings = {cam_point.normalized()};
    input.desired_bearings = {Eigen::Vector3d::UnitZ()};
    input.current_distances = {cam_point.norm()};
    const SphericalFeatureError features = spherical_feature_error(input, geometry::SphereFrame::modified);
    if (std::sin(features.current[0].theta) < 0.05 || std::abs(features.current[0].phi) > geometry::pi - 0.05) {
      continue;  // away from the poles and the ±π cut, where finite differences break down
    }
    const Eigen::Matrix<double, 2, 2> LJ =
        features.interaction * robot_camera_jacobian(robot_T_sphere(robot_T_cam, geometry::SphereFrame::modified));
    const double h = 1e-6;
    for (const geometry::UnicycleVelocity u : {geometry::UnicycleVelocity{1.0, 0.0}, geometry::UnicycleVelocity{0.0, 1.0}}) {
      const geometry::UnicycleVelocity back{-u.linear, -u.angular};
      const Eigen::Vector2d numeric = (features_at(integrate_unicycle(pose, u, h), robot_T_cam, point) -
                                       features_at(integrate_unicycle(pose, back, h), robot_T_cam, point)) /
                                      (2.0 * h);
      EXPECT_LT((numeric - LJ * Eigen::Vector2d(u.linear, u.angular)).norm(), 1e-6);
    }
  }
}

TEST(SphericalFeatures, ModifiedSphereFrameOfALevelCameraHasTheRobotsAxes) {
  const Eigen::Isometry3d robot_T_sphere_frame =
      robot_T_sphere(geometry::robot_T_cam(0.3, -0.1, 1.2), geometry::SphereFrame::modified);
  EXPECT_LT((robot_T_sphere_frame.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_LT((robot_T_sphere_frame.translation() - Eigen::Vector3d(0.3, -0.1, 1.2)).norm(), 1e-12);
}

TEST(SphericalFeatures, PerspectiveInputLandsOnTheSphereAtTheTrueDistance) {
  ServoInput input;
  input.points = {{.current = {0.5, -0.25}, .desired = {0.0, 0.0}, .current_depth = 2.0, .desired_depth = 3.0}};
  const SphericalServoInput sphere = spherical_input(input);
  const Eigen::Vector3d point = 2.0 * Eigen::Vector3d(0.5, -0.25, 1.0);
  EXPECT_LT((sphere.current_bearings[0] - point.normalized()).norm(), 1e-15);
  EXPECT_NEAR(sphere.current_distances[0], point.norm(), 1e-12);
  EXPECT_NEAR(sphere.desired_distances[0], 3.0, 1e-12);
}

TEST(SphericalFeatures, AzimuthErrorTakesTheShortWayAcrossTheCut) {
  // φ = 170° and φ* = −170° differ by −20°, not 340° (the broken lines of THESIS Fig. C.3 are the plot's, not
  // the error's).
  const geometry::SphericalCamera conventional(geometry::SphereFrame::conventional);
  SphericalServoInput input;
  input.current_bearings = {conventional.sphere_point({1.0, geometry::deg_to_rad(170.0)})};
  input.desired_bearings = {conventional.sphere_point({1.0, geometry::deg_to_rad(-170.0)})};
  input.current_distances = {2.0};
  const SphericalFeatureError features = spherical_feature_error(input, geometry::SphereFrame::conventional);
  EXPECT_NEAR(features.error(0), 0.0, 1e-12);
  EXPECT_NEAR(features.error(1), geometry::deg_to_rad(-20.0), 1e-12);
}

TEST(SphericalFeatures, BadInputsAreRejected) {
  SphericalServoInput input;
  input.current_bearings = {Eigen::Vector3d::UnitX()};
  input.desired_bearings = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
  input.current_distances = {1.0};
  EXPECT_THAT([&] { spherical_feature_error(input, geometry::SphereFrame::modified); },
              ThrowsMessage<InputError>(HasSubstr("1 current points but 2 desired points")));
  input.desired_bearings.pop_back();
  input.current_distances = {0.0};
  EXPECT_THAT([&] { spherical_feature_error(input, geometry::SphereFrame::modified); },
              ThrowsMessage<InputError>(HasSubstr("current distances must be > 0")));
  input.current_distances = {1.0};
  EXPECT_THAT([&] { spherical_feature_error(input, geometry::SphereFrame::modified, 4); },
              ThrowsMessage<InputError>(HasSubstr("needs at least 4 points")));
}

}  // namespace
}  // namespace vsnav::control
