#include "vsnav/vision/poster_quad.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace vsnav::vision {

std::optional<Quad> map_quad(const Eigen::Matrix3d& cur_H_ref, const Quad& ref_corners) {
  Quad mapped;
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector3d p = cur_H_ref * ref_corners[i].homogeneous();
    if (!p.allFinite() || std::abs(p.z()) < 1e-12 * std::max(1.0, p.head<2>().norm())) {
      return std::nullopt;
    }
    mapped[i] = p.hnormalized();
  }
  return mapped;
}

double signed_area(const Quad& corners) {
  double area = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector2d& a = corners[i];
    const Eigen::Vector2d& b = corners[(i + 1) % 4];
    area += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * area;
}

bool is_plausible_poster_image(const Eigen::Matrix3d& cur_H_ref, const Quad& ref_corners, double min_area_ratio,
                               double max_area_ratio) {
  // Every corner on the same side of the line at infinity (the plane does not cross behind the camera).
  double w_sign = 0.0;
  for (const Eigen::Vector2d& c : ref_corners) {
    const double w = (cur_H_ref * c.homogeneous()).z();
    if (!std::isfinite(w) || w == 0.0 || (w_sign != 0.0 && w * w_sign < 0.0)) {
      return false;
    }
    w_sign = w > 0.0 ? 1.0 : -1.0;
  }
  const auto mapped = map_quad(cur_H_ref, ref_corners);
  if (!mapped) {
    return false;
  }
  const double ref_area = signed_area(ref_corners);
  const double ratio = signed_area(*mapped) / ref_area;
  if (!(ratio >= min_area_ratio && ratio <= max_area_ratio)) {
    return false;  // also rejects a flipped orientation (ratio < 0)
  }
  const double orientation = ref_area > 0.0 ? 1.0 : -1.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector2d e1 = (*mapped)[(i + 1) % 4] - (*mapped)[i];
    const Eigen::Vector2d e2 = (*mapped)[(i + 2) % 4] - (*mapped)[(i + 1) % 4];
    if ((e1.x() * e2.y() - e1.y() * e2.x()) * orientation <= 0.0) {
      return false;  // a reflex or degenerate vertex: not convex
    }
  }
  return true;
}

}  // namespace vsnav::vision
