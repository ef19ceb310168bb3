#include "point_homography.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <string>

#include "vsnav/error.hpp"

namespace vsnav::experiments::detail {

namespace {

// Hartley's conditioning: centroid to the origin, mean distance √2.
Eigen::Matrix3d conditioning(std::span<const Eigen::Vector2d> points) {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : points) {
    centroid += p;
  }
  centroid /= static_cast<double>(points.size());
  double mean_distance = 0.0;
  for (const Eigen::Vector2d& p : points) {
    mean_distance += (p - centroid).norm();
  }
  mean_distance /= static_cast<double>(points.size());
  const double scale = mean_distance > 0.0 ? std::sqrt(2.0) / mean_distance : 1.0;
  Eigen::Matrix3d T;
  T << scale, 0.0, -scale * centroid.x(), 0.0, scale, -scale * centroid.y(), 0.0, 0.0, 1.0;
  return T;
}

}  // namespace

Eigen::Matrix3d homography_from_points(std::span<const Eigen::Vector2d> from, std::span<const Eigen::Vector2d> to) {
  if (from.size() != to.size() || from.size() < 4) {
    throw InputError("homography from points needs at least 4 matches of equal count (got " +
                     std::to_string(from.size()) + " and " + std::to_string(to.size()) + ")");
  }
  const Eigen::Matrix3d T_from = conditioning(from);
  const Eigen::Matrix3d T_to = conditioning(to);
  Eigen::MatrixXd A(2 * from.size(), 9);
  for (std::size_t i = 0; i < from.size(); ++i) {
    const Eigen::Vector3d p = T_from * from[i].homogeneous();
    const Eigen::Vector3d q = T_to * to[i].homogeneous();
    const auto row = static_cast<Eigen::Index>(2 * i);
    // Two rows of q × (H p) = 0.
    A.row(row) << 0.0, 0.0, 0.0, -q.z() * p.transpose(), q.y() * p.transpose();
    A.row(row + 1) << q.z() * p.transpose(), 0.0, 0.0, 0.0, -q.x() * p.transpose();
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  const Eigen::VectorXd h = svd.matrixV().col(8);
  Eigen::Matrix3d H_conditioned;
  H_conditioned << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), h(8);
  return T_to.inverse() * H_conditioned * T_from;
}

}  // namespace vsnav::experiments::detail
