#include "vsnav/control/hybrid_servo.hpp"

#include <Eigen/LU>
#include <utility>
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

// The 3-D centroids of the points in the current and the desired view, from their normalized coordinates and
// depths.
std::pair<Eigen::Vector3d, Eigen::Vector3d> centroids(const std::vector<ServoPoint>& points) {
  Eigen::Vector3d current = Eigen::Vector3d::Zero();
  Eigen::Vector3d desired = Eigen::Vector3d::Zero();
  for (const ServoPoint& p : points) {
    current += *p.current_depth * Eigen::Vector3d(p.current.x(), p.current.y(), 1.0);
    desired += *p.desired_depth * Eigen::Vector3d(p.desired.x(), p.desired.y(), 1.0);
  }
  const double n = static_cast<double>(points.size());
  return {current / n, desired / n};
}

}  // namespace

ServoOutput HybridServo::compute(const ServoInput& input) const {
  detail::require_points(input, 1, true, true, name());
  const auto [current, desired] = centroids(input.points);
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
