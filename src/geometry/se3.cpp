#include "vsnav/geometry/se3.hpp"

#include <cmath>
#include <string>

#include "input_checks.hpp"

namespace vsnav::geometry {

Eigen::Matrix3d rotation_x(double angle) { return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()).matrix(); }
Eigen::Matrix3d rotation_y(double angle) { return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).matrix(); }
Eigen::Matrix3d rotation_z(double angle) { return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).matrix(); }

Eigen::Matrix3d rotation_about(const Eigen::Vector3d& axis, double angle) {
  detail::require_finite(axis, "rotation axis");
  detail::require_finite(angle, "rotation angle");
  const double norm = axis.norm();
  if (norm == 0.0) {
    throw InputError("rotation axis is the zero vector; give a direction");
  }
  return Eigen::AngleAxisd(angle, axis / norm).matrix();
}

Eigen::Vector3d theta_u(const Eigen::Matrix3d& rotation) {
  detail::require_finite(rotation, "rotation");
  const double orthonormality_error = (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).norm();
  if (orthonormality_error > 1e-6 || rotation.determinant() < 0.0) {
    throw InputError("theta_u needs a rotation matrix (RᵀR = I, det R = +1); ‖RᵀR − I‖ = " +
                     std::to_string(orthonormality_error));
  }
  // Through the quaternion: Eigen's conversion is accurate for every angle, including θ near π where
  // the (R − Rᵀ)/(2 sin θ) formula loses the axis. Eigen returns θ ∈ [0, π].
  const Eigen::AngleAxisd angle_axis(Eigen::Quaterniond(rotation).normalized());
  return angle_axis.angle() * angle_axis.axis();
}

Eigen::Matrix3d rotation_from_theta_u(const Eigen::Vector3d& theta_u) {
  detail::require_finite(theta_u, "theta_u");
  const double angle = theta_u.norm();
  if (angle == 0.0) {
    return Eigen::Matrix3d::Identity();
  }
  return Eigen::AngleAxisd(angle, theta_u / angle).matrix();
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(),
       v.z(), 0.0, -v.x(),
       -v.y(), v.x(), 0.0;
  return m;
}

Eigen::Isometry3d make_isometry(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.linear() = rotation;
  motion.translation() = translation;
  return motion;
}

Eigen::Matrix3d robot_R_optical() {
  Eigen::Matrix3d r;
  // Columns: the optical x (right), y (down) and z (forward) axes in robot coordinates.
  r << 0.0, 0.0, 1.0,
       -1.0, 0.0, 0.0,
       0.0, -1.0, 0.0;
  return r;
}

Eigen::Isometry3d robot_T_cam(double forward, double left, double height, double tilt_down) {
  detail::require_finite(Eigen::Vector4d(forward, left, height, tilt_down), "camera mounting (forward, left, height, tilt)");
  // Pitching the optical axis towards the floor (+y optical) is a rotation about optical x by −tilt.
  return make_isometry(robot_R_optical() * rotation_x(-tilt_down), Eigen::Vector3d(forward, left, height));
}

Eigen::Isometry3d to_isometry3(const Pose2& pose) {
  return make_isometry(rotation_z(pose.theta), Eigen::Vector3d(pose.x, pose.y, 0.0));
}

}  // namespace vsnav::geometry
