#include "vsnav/control/spherical_servo.hpp"

#include <Eigen/LU>
#include <cmath>

#include "command_bounds.hpp"
#include "vsnav/error.hpp"

namespace vsnav::control {

SphericalServo::SphericalServo(SphericalServoMode mode, const ServoLawParams& params,
                               const Eigen::Isometry3d& robot_T_cam)
    : mode_(mode),
      params_(params),
      jacobian_(robot_camera_jacobian(robot_T_sphere(robot_T_cam, geometry::SphereFrame::modified))) {
  validate(params_);
}

std::string_view SphericalServo::name() const {
  switch (mode_) {
    case SphericalServoMode::constant_velocity:
      return "sibvs";
    case SphericalServoMode::scaled_error:
      return "sibvs-scaled-error";
    case SphericalServoMode::scaled_velocity:
      return "sibvs-scaled-velocity";
  }
  return "sibvs";
}

ServoOutput SphericalServo::compute(const ServoInput& input) const { return compute_spherical(spherical_input(input)); }

ServoOutput SphericalServo::compute_spherical(const SphericalServoInput& input) const {
  const SphericalFeatureError features = spherical_feature_error(input, geometry::SphereFrame::modified);
  const Eigen::VectorXd& error = features.error;
  const Eigen::MatrixXd LJ = features.interaction * jacobian_;
  geometry::UnicycleVelocity command;
  if (mode_ == SphericalServoMode::constant_velocity) {
    // (a) as THESIS §6 with the spherical matrix: ω = −L_ω⁺(λ e + L_υ υ).
    const Eigen::VectorXd L_v = LJ.col(0);
    const Eigen::VectorXd L_w = LJ.col(1);
    const double v = params_.linear_velocity;
    command = {v, -L_w.dot(params_.gain * error + L_v * v) / L_w.squaredNorm()};
  } else {
    const Eigen::Matrix2d normal = LJ.transpose() * LJ;
    if (std::abs(normal.determinant()) < 1e-18) {
      throw InputError(std::string(name()) + ": the features do not constrain the robot's motion (L J is singular)");
    }
    const Eigen::MatrixXd pseudo_inverse = normal.inverse() * LJ.transpose();
    Eigen::Vector2d robot;
    if (mode_ == SphericalServoMode::scaled_error) {
      Eigen::VectorXd scale(error.size());
      for (Eigen::Index row = 0; row < error.size(); row += 2) {
        scale(row) = params_.spherical.lambda_theta;
        scale(row + 1) = params_.spherical.lambda_phi;
      }
      robot = -pseudo_inverse * scale.cwiseProduct(error);  // (b) ė = −Λ e
    } else {
      robot = -(pseudo_inverse * error)
                   .cwiseProduct(Eigen::Vector2d(params_.spherical.lambda_linear, params_.spherical.lambda_angular));  // (c)
    }
    command = detail::scale_into_bounds({robot.x(), robot.y()}, params_.max_linear_velocity,
                                        params_.max_angular_velocity);
  }
  return {command, error.norm(), false};
}

}  // namespace vsnav::control
