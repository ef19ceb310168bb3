#include "vsnav/control/spherical_features.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "servo_inputs.hpp"
#include "vsnav/control/interaction_matrix.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/se3.hpp"
#include "vsnav/parameter_checks.hpp"

namespace vsnav::control {

namespace {

void require_distances(const std::vector<double>& distances, std::size_t n, const char* which) {
  if (distances.size() != n) {
    throw InputError("spherical features: " + std::to_string(n) + " points but " + std::to_string(distances.size()) +
                     " " + which);
  }
  for (const double r : distances) {
    if (!std::isfinite(r) || r <= 0.0) {
      throw InputError(std::string("spherical features: ") + which + " must be > 0 (got " + format_number(r) +
                       ")");
    }
  }
}

}  // namespace

SphericalServoInput spherical_input(const ServoInput& input) {
  // The desired depths are optional: only the laws that rebuild the target plane need R*.
  const bool desired_depths = std::any_of(input.points.begin(), input.points.end(),
                                          [](const ServoPoint& p) { return p.desired_depth.has_value(); });
  detail::require_points(input, 1, true, desired_depths, "spherical features");
  SphericalServoInput sphere;
  for (const ServoPoint& p : input.points) {
    const Eigen::Vector3d current = p.current.homogeneous();
    const Eigen::Vector3d desired = p.desired.homogeneous();
    sphere.current_bearings.push_back(current.normalized());
    sphere.desired_bearings.push_back(desired.normalized());
    sphere.current_distances.push_back(*p.current_depth * current.norm());
    if (desired_depths) {
      sphere.desired_distances.push_back(*p.desired_depth * desired.norm());
    }
  }
  sphere.desired_T_current = input.desired_T_current;
  return sphere;
}

SphericalFeatureError spherical_feature_error(const SphericalServoInput& input, geometry::SphereFrame frame,
                                              std::size_t minimum_points) {
  const std::size_t n = input.current_bearings.size();
  if (n < minimum_points) {
    throw InputError("spherical features: needs at least " + std::to_string(minimum_points) + " points (got " +
                     std::to_string(n) + ")");
  }
  if (input.desired_bearings.size() != n) {
    throw InputError("spherical features: " + std::to_string(n) + " current points but " +
                     std::to_string(input.desired_bearings.size()) + " desired points");
  }
  require_distances(input.current_distances, n, "current distances");
  const geometry::SphericalCamera sphere(frame);
  SphericalFeatureError features;
  features.error.resize(static_cast<Eigen::Index>(2 * n));
  features.interaction.resize(static_cast<Eigen::Index>(2 * n), 6);
  for (std::size_t i = 0; i < n; ++i) {
    // project() normalizes and rejects the zero vector, so any bearing length is accepted.
    const geometry::SphericalPoint s = sphere.coordinates(sphere.project(input.current_bearings[i]));
    const geometry::SphericalPoint s_star = sphere.coordinates(sphere.project(input.desired_bearings[i]));
    const auto row = static_cast<Eigen::Index>(2 * i);
    features.error(row) = s.theta - s_star.theta;
    features.error(row + 1) = geometry::angle_difference(s.phi, s_star.phi);
    features.interaction.middleRows<2>(row) = spherical_interaction_matrix(s, input.current_distances[i]);
    features.current.push_back(s);
    features.desired.push_back(s_star);
  }
  return features;
}

Eigen::Matrix3d cam_R_sphere(geometry::SphereFrame frame) {
  const geometry::SphericalCamera sphere(frame);
  Eigen::Matrix3d rotation;
  for (int axis = 0; axis < 3; ++axis) {
    rotation.col(axis) = sphere.optical_from_sphere(Eigen::Vector3d::Unit(axis));
  }
  return rotation;
}

Eigen::Isometry3d robot_T_sphere(const Eigen::Isometry3d& robot_T_cam, geometry::SphereFrame frame) {
  return robot_T_cam * geometry::make_isometry(cam_R_sphere(frame), Eigen::Vector3d::Zero());
}

}  // namespace vsnav::control
