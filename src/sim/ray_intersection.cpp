#include "vsnav/sim/ray_intersection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vsnav/geometry/polyline.hpp"
#include "vsnav/geometry/pose2.hpp"

namespace vsnav::sim {

std::optional<SegmentHit> intersect_lines(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                                          const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  // origin + t d = a + s (b − a): Cramer's rule on the 2×2 system.
  const Eigen::Vector2d edge = b - a;
  const double denominator = geometry::cross(direction, edge);
  if (denominator == 0.0) {
    return std::nullopt;
  }
  const Eigen::Vector2d to_a = a - origin;
  return SegmentHit{geometry::cross(to_a, edge) / denominator, geometry::cross(to_a, direction) / denominator};
}

std::optional<SegmentHit> intersect_ray_segment(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                                                const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const std::optional<SegmentHit> hit = intersect_lines(origin, direction, a, b);
  if (!hit || hit->t < 0.0 || hit->s < 0.0 || hit->s > 1.0) {
    return std::nullopt;
  }
  return hit;
}

std::optional<RayInterval> intersect_ray_box(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                                             const BoxObstacle& box) {
  // In the box frame the footprint is the axis-aligned rectangle |x| ≤ size.x/2, |y| ≤ size.y/2.
  const geometry::Pose2 world_T_box{box.center.x(), box.center.y(), box.yaw};
  const Eigen::Matrix2d box_R_world = world_T_box.rotation().transpose();
  const Eigen::Vector2d o = box_R_world * (origin - box.center);
  const Eigen::Vector2d d = box_R_world * direction;
  const Eigen::Vector2d half = 0.5 * box.size;

  double t_enter = -std::numeric_limits<double>::infinity();
  double t_exit = std::numeric_limits<double>::infinity();
  Eigen::Vector2d box_normal = Eigen::Vector2d::Zero();
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0.0) {
      if (std::abs(o[axis]) > half[axis]) {
        return std::nullopt;
      }
      continue;
    }
    double t_near = (-half[axis] - o[axis]) / d[axis];
    double t_far = (half[axis] - o[axis]) / d[axis];
    // Entering through the −half side when moving in +axis, so the entry normal points to −axis.
    double normal_sign = -1.0;
    if (t_near > t_far) {
      std::swap(t_near, t_far);
      normal_sign = 1.0;
    }
    if (t_near > t_enter) {
      t_enter = t_near;
      box_normal = Eigen::Vector2d::Zero();
      box_normal[axis] = normal_sign;
    }
    t_exit = std::min(t_exit, t_far);
  }
  if (t_enter > t_exit || t_exit < 0.0) {
    return std::nullopt;
  }
  return RayInterval{t_enter, t_exit, world_T_box.rotation() * box_normal};
}

std::optional<RayInterval> intersect_ray_circle(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                                                const Eigen::Vector2d& center, double radius) {
  // |o + t d − c|² = r²: a t² + 2 b t + c = 0 with the half-b form for accuracy.
  const Eigen::Vector2d offset = origin - center;
  const double a = direction.squaredNorm();
  const double half_b = offset.dot(direction);
  const double c = offset.squaredNorm() - radius * radius;
  const double discriminant = half_b * half_b - a * c;
  if (a == 0.0 || discriminant < 0.0) {
    return std::nullopt;
  }
  const double root = std::sqrt(discriminant);
  // Cancellation-free roots: q = −(b + sign(b) √Δ), t₁ = q / a, t₂ = c / q.
  const double q = -(half_b + std::copysign(root, half_b));
  double t_enter = q / a;
  double t_exit = q != 0.0 ? c / q : t_enter;
  if (t_enter > t_exit) {
    std::swap(t_enter, t_exit);
  }
  if (t_exit < 0.0) {
    return std::nullopt;
  }
  const Eigen::Vector2d normal = (offset + t_enter * direction) / radius;
  return RayInterval{t_enter, t_exit, normal};
}

std::optional<RayInterval> intersect_ray_obstacle(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                                                  const Obstacle& obstacle) {
  if (const auto* box = std::get_if<BoxObstacle>(&obstacle)) {
    return intersect_ray_box(origin, direction, *box);
  }
  const auto& cylinder = std::get<CylinderObstacle>(obstacle);
  return intersect_ray_circle(origin, direction, cylinder.center, cylinder.radius);
}

}  // namespace vsnav::sim
