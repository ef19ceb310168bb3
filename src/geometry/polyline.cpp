#include "vsnav/geometry/polyline.hpp"

#include <algorithm>

namespace vsnav::geometry {

double signed_triangle_area(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& p2) {
  // Expanding the 3×3 determinant along its row of ones.
  return 0.5 * ((p1.x() - p0.x()) * (p2.y() - p0.y()) - (p2.x() - p0.x()) * (p1.y() - p0.y()));
}

Eigen::Vector2d closest_point_on_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length_sq = ab.squaredNorm();
  if (length_sq == 0.0) {
    return a;
  }
  const double s = std::clamp((p - a).dot(ab) / length_sq, 0.0, 1.0);
  return a + s * ab;
}

double point_segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (p - closest_point_on_segment(p, a, b)).norm();
}

double polyline_length(std::span<const Eigen::Vector2d> points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    length += (points[i] - points[i - 1]).norm();
  }
  return length;
}

}  // namespace vsnav::geometry
