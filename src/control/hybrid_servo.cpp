#include "vsnav/control/hybrid_servo.hpp"

#include <Eigen/LU>
#include <cmath>

#include "command_bounds.hpp"
#include "servo_inputs.hpp"
#include "vsnav/control/interaction_matrix.hpp"
#include "vsnav/geometry/se3.hpp"

namespace vsnav::control {

HybridServo::HybridServo(const ServoLawParams& params, const Eigen::Isometry3d& robot_T_cam)
    : params_(params), jacobian_(robot_camera_jacobian(robot_T_cam)) {
  validate(params_);
}

namespace {

// The 3-D centroid of points seen at normalized coordinates with depths.
Eigen::Vector3d centroid(const std::vector<Eigen::Vector2d>& points, const std::vector<double>& depths) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < points.size(); ++i) {
    sum += depths[i] * Eigen::Vector3d(points[i].x(), points[i].y(), 1.0);
  }
  return sum / static_cast<double>(points.size());
}

}  // namespace

ServoOutput HybridServo::compute(const ServoInput& input) const {
  detail::require_points(input, 1, true, true, name());
  const Eigen::Vector3d current = centroid(input.current_points, input.current_depths);
  const Eigen::Vector3d desired = centroid(input.desired_points, input.desired_depths);
  const Eigen::Vector2d x(current.x() / current.z(), current.y() / current.z());
  const Eigen::Vector2d x_star(desired.x() / desired.z(), desired.y() / desired.z());
  const double rho = current.z() / desired.z();
  const Eigen::Vector3d theta_u = geometry::theta_u(input.desired_T_current.linear());
  Eigen::Matrix<double, 6, 1> error;
  error << x - x_star, std::log(rho), theta_u;
  const HybridInteractionMatrix L = hybrid_interaction_matrix(x, desired.z(), rho, theta_u);
  const Eigen::Matrix<double, 6, 2> LJ = L * jacobian_;
  // ė ≈ L J (υ, ω) = −λ e in the least-squares sense.
  const Eigen::Vector2d robot = -params_.gain * (LJ.transpose() * LJ).inverse() * LJ.transpose() * error;
  const geometry::UnicycleVelocity bounded =
      detail::scale_into_bounds({robot.x(), robot.y()}, params_.max_linear_velocity, params_.max_angular_velocity);
  return {bounded, error.norm(), false};
}

}  // namespace vsnav::control
