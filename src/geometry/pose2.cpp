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

Pose2 unicycle_motion(const Pose2& world_T_robot, double linear, double angular, double dt) {
  // The chord of the arc has length υt·sinc(ωt/2) and points along the mean heading θ + ωt/2. sinc is
  // evaluated by its series near 0, where sin(x)/x would lose digits and straight motion must stay exact.
  const double half_turn = 0.5 * angular * dt;
  const double sinc = std::abs(half_turn) < 1e-4 ? 1.0 - half_turn * half_turn / 6.0 : std::sin(half_turn) / half_turn;
  const double chord = linear * dt * sinc;
  const double mean_heading = world_T_robot.theta + half_turn;
  return {world_T_robot.x + chord * std::cos(mean_heading), world_T_robot.y + chord * std::sin(mean_heading),
          wrap_angle(world_T_robot.theta + angular * dt)};
}

}  // namespace vsnav::geometry
