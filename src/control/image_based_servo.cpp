#include "vsnav/control/image_based_servo.hpp"

#include <cmath>

#include "servo_inputs.hpp"
#include "vsnav/control/interaction_matrix.hpp"

namespace vsnav::control {

ImageBasedServo::ImageBasedServo(ImageFeatureKind kind, const ServoLawParams& params,
                                 const Eigen::Isometry3d& robot_T_cam)
    : kind_(kind), params_(params), jacobian_(robot_camera_jacobian(robot_T_cam)) {
  validate(params_);
}

std::string_view ImageBasedServo::name() const {
  switch (kind_) {
    case ImageFeatureKind::points:
      return "ijp";
    case ImageFeatureKind::points_uniform:
      return "ijpu";
    case ImageFeatureKind::centroid:
      return "ijc";
    case ImageFeatureKind::centroid_uniform:
      return "ijcu";
  }
  return "ijp";
}

ServoOutput ImageBasedServo::compute(const ServoInput& input) const {
  const bool uniform = kind_ == ImageFeatureKind::points_uniform || kind_ == ImageFeatureKind::centroid_uniform;
  const bool centroid = kind_ == ImageFeatureKind::centroid || kind_ == ImageFeatureKind::centroid_uniform;
  detail::require_points(input, 1, !uniform, false, name());
  const std::size_t n = input.points.size();
  const auto depth_of = [&](const ServoPoint& p) { return uniform ? params_.uniform_depth : *p.current_depth; };

  Eigen::VectorXd error;
  Eigen::MatrixXd L;
  if (centroid) {
    // IJC / IJCU: s = the centroid, L = the mean of the points' interaction matrices.
    Eigen::Vector2d s = Eigen::Vector2d::Zero();
    Eigen::Vector2d s_star = Eigen::Vector2d::Zero();
    PointInteractionMatrix L_mean = PointInteractionMatrix::Zero();
    for (const ServoPoint& p : input.points) {
      s += p.current;
      s_star += p.desired;
      L_mean += point_interaction_matrix(p.current, depth_of(p));
    }
    const double inverse_n = 1.0 / static_cast<double>(n);
    error = (s - s_star) * inverse_n;
    L = L_mean * inverse_n;
  } else {
    error.resize(static_cast<Eigen::Index>(2 * n));
    L.resize(static_cast<Eigen::Index>(2 * n), 6);
    for (std::size_t i = 0; i < n; ++i) {
      const auto row = static_cast<Eigen::Index>(2 * i);
      const ServoPoint& p = input.points[i];
      error.segment<2>(row) = p.current - p.desired;
      L.middleRows<2>(row) = point_interaction_matrix(p.current, depth_of(p));
    }
  }
  const double error_norm = error.norm();
  const double v = params_.linear_velocity_mode == LinearVelocityMode::constant
                       ? params_.linear_velocity
                       : params_.linear_velocity * std::tanh(image_point_error(input) / params_.profile_error_scale);
  const Eigen::VectorXd L_v = L * jacobian_.col(0);
  const Eigen::VectorXd L_w = L * jacobian_.col(1);
  const double squared = L_w.squaredNorm();
  if (squared < 1e-18) {
    throw InputError(std::string(name()) + ": the features do not move when the robot turns (L_s J_omega = 0)");
  }
  // ω = −L_{s,ω}⁺ (λ e + L_{s,υ} υ) with the pseudo-inverse of a column, L⁺ = Lᵀ / ‖L‖².
  const double omega = -L_w.dot(params_.gain * error + L_v * v) / squared;
  return {{v, omega}, error_norm, false};
}

}  // namespace vsnav::control
