#include "vsnav/geometry/pose2.hpp"

#include <cmath>

#include "vsnav/geometry/angle.hpp"

namespace vsnav::geometry {

Eigen::Matrix2d Pose2::rotation() const {
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

Pose2 Pose2::inverse() const {
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  return {-c * x - s * y, s * x - c * y, wrap_angle(-theta)};
}

Eigen::Vector2d Pose2::transform(const Eigen::Vector2d& b_point) const {
  return rotation() * b_point + translation();
}

Pose2 Pose2::operator*(const Pose2& b_T_c) const {
  const Eigen::Vector2d t = transform(b_T_c.translation());
  return {t.x(), t.y(), wrap_angle(theta + b_T_c.theta)};
}

Pose2 between(const Pose2& world_T_a, const Pose2& world_T_b) { return world_T_a.inverse() * world_T_b; }

}  // namespace vsnav::geometry
