#include "vsnav/geometry/spherical_camera.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "input_checks.hpp"

namespace vsnav::geometry {

Eigen::Vector3d SphericalCamera::project(const Eigen::Vector3d& cam_point) const {
  detail::require_finite(cam_point, "point projected on the sphere");
  const double range = cam_point.norm();
  if (range == 0.0) {
    throw InputError("the camera centre has no projection on the unit sphere");
  }
  return sphere_from_optical(cam_point / range);
}

Eigen::Vector3d SphericalCamera::project_normalized(const Eigen::Vector2d& normalized) const {
  return project(normalized.homogeneous());
}

SphericalPoint SphericalCamera::coordinates(const Eigen::Vector3d& sphere_point) const {
  return {std::atan2(sphere_point.head<2>().norm(), sphere_point.z()),
          std::atan2(sphere_point.y(), sphere_point.x())};
}

Eigen::Vector3d SphericalCamera::sphere_point(const SphericalPoint& coordinates) const {
  const double s = std::sin(coordinates.theta);
  return {s * std::cos(coordinates.phi), s * std::sin(coordinates.phi), std::cos(coordinates.theta)};
}

Eigen::Vector3d SphericalCamera::optical_from_sphere(const Eigen::Vector3d& v) const {
  if (frame_ == SphereFrame::conventional) {
    return v;
  }
  // modified (x forward, y left, z up) → optical (x right, y down, z forward)
  return {-v.y(), -v.z(), v.x()};
}

Eigen::Vector3d SphericalCamera::sphere_from_optical(const Eigen::Vector3d& v) const {
  if (frame_ == SphereFrame::conventional) {
    return v;
  }
  return {v.z(), -v.x(), -v.y()};
}

}  // namespace vsnav::geometry
