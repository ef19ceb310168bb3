#include "vsnav/control/pose_based_servo.hpp"

#include <Eigen/LU>

#include "command_bounds.hpp"
#include "vsnav/geometry/se3.hpp"
#include "vsnav/parameter_checks.hpp"

namespace vsnav::control {

PoseBasedServo::PoseBasedServo(const ServoLawParams& params, const Eigen::Isometry3d& robot_T_cam)
    : params_(params), jacobian_(robot_camera_jacobian(robot_T_cam)) {
  validate(params_);
}

ServoOutput PoseBasedServo::compute(const ServoInput& input) const {
  const Eigen::Matrix3d desired_R_current = input.desired_T_current.linear();
  const Eigen::Vector3d desired_t_current = input.desired_T_current.translation();
  const Eigen::Vector3d theta_u = geometry::theta_u(desired_R_current);
  Twist error;
  error << desired_t_current, theta_u;
  // PBVS: the camera twist that makes t and θu decay as −λ (expressed in the current camera frame).
  Twist camera_twist;
  camera_twist << -params_.gain * desired_R_current.transpose() * desired_t_current, -params_.gain * theta_u;
  // The unicycle's nearest twist in the least-squares sense, (υ, ω) = (JᵀJ)⁻¹ Jᵀ v_c.
  const Eigen::Vector2d robot = (jacobian_.transpose() * jacobian_).inverse() * jacobian_.transpose() * camera_twist;
  const geometry::UnicycleVelocity bounded =
      detail::scale_into_bounds({robot.x(), robot.y()}, params_.max_linear_velocity, params_.max_angular_velocity);
  return {bounded, error.norm(), false};
}

}  // namespace vsnav::control
