#include "vsnav/control/interaction_matrix.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "support/random.hpp"
#include "vsnav/control/robot_camera_jacobian.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/se3.hpp"

namespace vsnav::control {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// The camera frame after moving with `twist` for `dt` (first order in the twist, which central
// differences make exact to second order).
Eigen::Isometry3d moved(const Twist& twist, double dt) {
  return geometry::make_isometry(geometry::rotation_from_theta_u(twist.tail<3>() * dt), twist.head<3>() * dt);
}

// d s / dt for the camera moving with `twist`, s evaluated on the camera displacement.
template <int N>
Eigen::Matrix<double, N, 1> numeric_rate(const std::function<Eigen::Matrix<double, N, 1>(const Eigen::Isometry3d&)>& s,
                                         const Twist& twist) {
  const double h = 1e-6;
  return (s(moved(twist, h)) - s(moved(twist, -h))) / (2.0 * h);
}

Twist random_twist(testutil::Rng& rng) {
  Twist v;
  for (int k = 0; k < 6; ++k) {
    v(k) = testutil::uniform(rng, -1.0, 1.0);
  }
  return v;
}

TEST(PointInteractionMatrix, MatchesFiniteDifferences) {
  testutil::Rng rng(31);
  for (int i = 0; i < testutil::property_cases(200); ++i) {
    SCOPED_TRACE(i);
    const Eigen::Vector3d P(testutil::uniform(rng, -1, 1), testutil::uniform(rng, -1, 1), testutil::uniform(rng, 0.5, 5));
    const Twist v = random_twist(rng);
    const std::function<Eigen::Vector2d(const Eigen::Isometry3d&)> s = [&](const Eigen::Isometry3d& cam0_T_cam) {
      const Eigen::Vector3d Q = cam0_T_cam.inverse() * P;
      return Eigen::Vector2d(Q.x() / Q.z(), Q.y() / Q.z());
    };
    const Eigen::Vector2d predicted = point_interaction_matrix({P.x() / P.z(), P.y() / P.z()}, P.z()) * v;
    EXPECT_LT((numeric_rate<2>(s, v) - predicted).norm(), 1e-6);
  }
}

TEST(SphericalInteractionMatrix, MatchesFiniteDifferencesInBothSphereFrames) {
  testutil::Rng rng(32);
  for (const auto frame : {geometry::SphereFrame::conventional, geometry::SphereFrame::modified}) {
    const geometry::SphericalCamera camera(frame);
    for (int i = 0; i < testutil::property_cases(200); ++i) {
      SCOPED_TRACE(i);
      const Eigen::Vector3d P(testutil::uniform(rng, -3, 3), testutil::uniform(rng, -3, 3), testutil::uniform(rng, -3, 3));
      if (P.norm() < 0.3) {
        continue;
      }
      const geometry::SphericalPoint p = camera.coordinates(camera.project(P));
      if (std::sin(p.theta) < 0.05 || std::abs(std::abs(p.phi) - geometry::pi) < 0.05) {
        continue;  // away from the poles and from the ±π cut of φ, where finite differences break down
      }
      // The twist is expressed in the sphere frame; the camera moves by its optical-frame equivalent.
      const Twist v_sphere = random_twist(rng);
      Twist v_optical;
      v_optical << camera.optical_from_sphere(v_sphere.head<3>()), camera.optical_from_sphere(v_sphere.tail<3>());
      const std::function<Eigen::Vector2d(const Eigen::Isometry3d&)> s = [&](const Eigen::Isometry3d& cam0_T_cam) {
        const geometry::SphericalPoint q = camera.coordinates(camera.project(cam0_T_cam.inverse() * P));
        return Eigen::Vector2d(q.theta, q.phi);
      };
      const Eigen::Vector2d predicted = spherical_interaction_matrix(p, P.norm()) * v_sphere;
      EXPECT_LT((numeric_rate<2>(s, v_optical) - predicted).norm(), 1e-6);
    }
  }
}

TEST(SphericalInteractionMatrix, ThesisPrintedTranslationSignsDisagreeWithFiniteDifferences) {
  // Eq. 3.35 as printed has the opposite signs on the three translational columns. For a pure translation the
  // printed form predicts the opposite rate, which the finite differences rule out: the checked form stands.
  testutil::Rng rng(35);
  const geometry::SphericalCamera camera(geometry::SphereFrame::conventional);
  for (int i = 0; i < testutil::property_cases(100); ++i) {
    SCOPED_TRACE(i);
    const Eigen::Vector3d P(testutil::uniform(rng, -2, 2), testutil::uniform(rng, -2, 2), testutil::uniform(rng, 1, 3));
    const geometry::SphericalPoint p = camera.coordinates(camera.project(P));
    Twist v = Twist::Zero();
    v.head<3>() = testutil::random_unit_vector(rng);
    const std::function<Eigen::Vector2d(const Eigen::Isometry3d&)> s = [&](const Eigen::Isometry3d& cam0_T_cam) {
      const geometry::SphericalPoint q = camera.coordinates(camera.project(cam0_T_cam.inverse() * P));
      return Eigen::Vector2d(q.theta, q.phi);
    };
    PointInteractionMatrix printed = spherical_interaction_matrix(p, P.norm());
    printed.leftCols<3>() *= -1.0;
    const Eigen::Vector2d numeric = numeric_rate<2>(s, v);
    EXPECT_LT((numeric - spherical_interaction_matrix(p, P.norm()) * v).norm(), 1e-6);
    if (numeric.norm() > 0.05) {  // a rate large enough that a sign flip is visible
      EXPECT_GT((numeric - printed * v).norm(), numeric.norm());
    }
  }
}

TEST(PlanarSphericalInteractionMatrix, IsTheFullMatrixForPlanarMotionOfEquation337) {
  // In the modified frame of a level camera, the robot moves in the sphere's x-y plane and turns about z:
  // only (υ_x, υ_y, ω_z) are excited, and the reduced matrix predicts the feature rates of such motions.
  testutil::Rng rng(36);
  const geometry::SphericalCamera camera(geometry::SphereFrame::modified);
  for (int i = 0; i < testutil::property_cases(200); ++i) {
    SCOPED_TRACE(i);
    const Eigen::Vector3d P_optical(testutil::uniform(rng, -2, 2), testutil::uniform(rng, -1, 1),
                                    testutil::uniform(rng, 0.5, 4));
    const geometry::SphericalPoint p = camera.coordinates(camera.project(P_optical));
    const double R = P_optical.norm();
    const Eigen::Vector3d planar(testutil::uniform(rng, -1, 1), testutil::uniform(rng, -1, 1),
                                 testutil::uniform(rng, -1, 1));
    Twist v_sphere = Twist::Zero();
    v_sphere << planar.x(), planar.y(), 0.0, 0.0, 0.0, planar.z();
    Twist v_optical;
    v_optical << camera.optical_from_sphere(v_sphere.head<3>()), camera.optical_from_sphere(v_sphere.tail<3>());
    const std::function<Eigen::Vector2d(const Eigen::Isometry3d&)> s = [&](const Eigen::Isometry3d& cam0_T_cam) {
      const geometry::SphericalPoint q = camera.coordinates(camera.project(cam0_T_cam.inverse() * P_optical));
      return Eigen::Vector2d(q.theta, q.phi);
    };
    const PlanarSphericalInteractionMatrix L = planar_spherical_interaction_matrix(p, R);
    EXPECT_LT((numeric_rate<2>(s, v_optical) - L * planar).norm(), 1e-6);
    const PointInteractionMatrix full = spherical_interaction_matrix(p, R);
    EXPECT_EQ(L.col(0), full.col(0));
    EXPECT_EQ(L.col(1), full.col(1));
    EXPECT_EQ(L.col(2), full.col(5));
    EXPECT_DOUBLE_EQ(L(0, 2), 0.0);  // eq. 3.37: a turn about the vertical leaves θ unchanged
    EXPECT_DOUBLE_EQ(L(1, 2), -1.0);
  }
}

TEST(HybridInteractionMatrix, MatchesFiniteDifferences) {
  testutil::Rng rng(33);
  for (int i = 0; i < testutil::property_cases(200); ++i) {
    SCOPED_TRACE(i);
    const Eigen::Isometry3d desired_T_current = geometry::make_isometry(
        testutil::random_rotation(rng, 2.5), {testutil::uniform(rng, -1, 1), testutil::uniform(rng, -1, 1),
                                              testutil::uniform(rng, -1, 1)});
    const Eigen::Vector3d desired_point(testutil::uniform(rng, -0.5, 0.5), testutil::uniform(rng, -0.5, 0.5),
                                        testutil::uniform(rng, 2.0, 4.0));
    const Eigen::Vector3d current_point = desired_T_current.inverse() * desired_point;
    if (current_point.z() < 0.5) {
      continue;
    }
    const Twist v = random_twist(rng);
    const std::function<Eigen::Matrix<double, 6, 1>(const Eigen::Isometry3d&)> s =
        [&](const Eigen::Isometry3d& cam0_T_cam) {
          const Eigen::Vector3d Q = cam0_T_cam.inverse() * current_point;
          Eigen::Matrix<double, 6, 1> features;
          features << Q.x() / Q.z(), Q.y() / Q.z(), std::log(Q.z() / desired_point.z()),
              geometry::theta_u((desired_T_current * cam0_T_cam).linear());
          return features;
        };
    const Eigen::Vector2d x(current_point.x() / current_point.z(), current_point.y() / current_point.z());
    const HybridInteractionMatrix L = hybrid_interaction_matrix(
        x, desired_point.z(), current_point.z() / desired_point.z(), geometry::theta_u(desired_T_current.linear()));
    EXPECT_LT((numeric_rate<6>(s, v) - L * v).norm(), 1e-5);
  }
}

TEST(InteractionMatrix, NonPositiveDepthsAreRejected) {
  EXPECT_THAT([] { point_interaction_matrix({0, 0}, 0.0); }, ThrowsMessage<InputError>(HasSubstr("depth Z must be > 0")));
  EXPECT_THAT([] { hybrid_interaction_matrix({0, 0}, 1.0, -1.0, Eigen::Vector3d::Zero()); },
              ThrowsMessage<InputError>(HasSubstr("rho")));
  EXPECT_THAT([] { spherical_interaction_matrix({0.0, 0.0}, 1.0); }, ThrowsMessage<InputError>(HasSubstr("polar axis")));
}

}  // namespace
}  // namespace vsnav::control
