#include "vsnav/control/symmetric_features.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "vsnav/error.hpp"
#include "vsnav/geometry/homography.hpp"

namespace vsnav::control {

namespace {

struct Plane {
  Eigen::Vector3d normal;  // unit, from the camera towards the plane
  double distance = 0.0;   // [m] > 0
};

// Least-squares plane through the points: the normal is the direction of least spread.
Plane fit_plane(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) {
    centroid += p;
  }
  centroid /= static_cast<double>(points.size());
  Eigen::MatrixXd centred(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i) {
    centred.row(static_cast<Eigen::Index>(i)) = (points[i] - centroid).transpose();
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeFullV);
  const Eigen::Vector3d spread = svd.singularValues();
  if (spread(1) <= 1e-9 * std::max(spread(0), 1e-300)) {
    throw InputError("symmetric virtual features: the desired points are collinear, they define no plane");
  }
  Eigen::Vector3d normal = svd.matrixV().col(2);
  if (normal.dot(centroid) < 0.0) {
    normal = -normal;
  }
  return {normal, normal.dot(centroid)};
}

}  // namespace

SphericalServoInput symmetric_virtual_input(const SphericalServoInput& input) {
  return symmetric_virtual_target(input).points;
}

SymmetricVirtualTarget symmetric_virtual_target(const SphericalServoInput& input) {
  const std::size_t n = input.desired_bearings.size();
  if (n < 3) {
    throw InputError("symmetric virtual features: need at least 3 desired points (got " + std::to_string(n) + ")");
  }
  if (input.desired_distances.size() != n) {
    throw InputError("symmetric virtual features: " + std::to_string(n) + " desired points but " +
                     std::to_string(input.desired_distances.size()) + " desired distances");
  }
  std::vector<Eigen::Vector3d> desired_points;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& b = input.desired_bearings[i];
    if (!(b.z() > 1e-9 * b.norm()) || !(input.desired_distances[i] > 0.0)) {
      throw InputError("symmetric virtual features: desired point " + std::to_string(i) +
                       " is not in front of the desired camera at a distance > 0");
    }
    desired_points.push_back(input.desired_distances[i] * b.normalized());
    const Eigen::Vector2d image = b.head<2>() / b.z();
    lo = lo.cwiseMin(image);
    hi = hi.cwiseMax(image);
  }
  const Plane plane = fit_plane(desired_points);
  const double a = 0.25 * ((hi - lo).x() + (hi - lo).y());
  const Eigen::Isometry3d current_T_desired = input.desired_T_current.inverse();
  const Eigen::Matrix3d current_H_desired = geometry::homography_from_motion(
      current_T_desired.linear(), current_T_desired.translation(), plane.normal, plane.distance);

  // The point of the plane on the reference ray (x, y, 1).
  const auto on_plane = [&](const Eigen::Vector2d& image) {
    const Eigen::Vector3d ray = image.homogeneous();
    const double along_normal = plane.normal.dot(ray);
    if (along_normal <= 1e-9) {
      throw InputError("symmetric virtual features: the target plane is seen edge-on from the desired camera");
    }
    return Eigen::Vector3d(ray * (plane.distance / along_normal));
  };
  SymmetricVirtualTarget target;
  target.points.desired_T_current = input.desired_T_current;
  const std::array<Eigen::Vector2d, 4> square{Eigen::Vector2d{a, a}, {-a, a}, {-a, -a}, {a, -a}};
  for (const Eigen::Vector2d& corner : square) {
    const Eigen::Vector3d desired_point = on_plane(corner);
    const Eigen::Vector3d current_point = current_H_desired * desired_point;
    target.points.desired_bearings.push_back(desired_point.normalized());
    target.points.desired_distances.push_back(desired_point.norm());
    target.points.current_bearings.push_back(current_point.normalized());
    target.points.current_distances.push_back(current_point.norm());
  }
  target.current_centre = current_H_desired * on_plane(Eigen::Vector2d::Zero());
  return target;
}

}  // namespace vsnav::control
