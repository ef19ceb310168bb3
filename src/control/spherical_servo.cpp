#include "vsnav/control/spherical_servo.hpp"

#include <Eigen/LU>
#include <cmath>

#include "command_bounds.hpp"
#include "servo_inputs.hpp"
#include "vsnav/control/interaction_matrix.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/se3.hpp"
#include "vsnav/geometry/spherical_camera.hpp"

namespace vsnav::control {

namespace {

// Pose of the modified sphere frame in the robot frame: the camera's position, the camera's axes re-assigned
// (x = optical axis, y = −optical x, z = −optical y).
Eigen::Isometry3d robot_T_sphere(const Eigen::Isometry3d& robot_T_cam) {
  const geometry::SphericalCamera sphere(geometry::SphereFrame::modified);
  Eigen::Matrix3d cam_R_sphere;
  for (int axis = 0; axis < 3; ++axis) {
    cam_R_sphere.col(axis) = sphere.optical_from_sphere(Eigen::Vector3d::Unit(axis));
  }
  return robot_T_cam * geometry::make_isometry(cam_R_sphere, Eigen::Vector3d::Zero());
}

}  // namespace

SphericalServo::SphericalServo(SphericalServoMode mode, const ServoLawParams& params,
                               const Eigen::Isometry3d& robot_T_cam)
    : mode_(mode), params_(params), jacobian_(robot_camera_jacobian(robot_T_sphere(robot_T_cam))) {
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

ServoOutput SphericalServo::compute(const ServoInput& input) const {
  detail::require_points(input, 1, true, false, name());
  const geometry::SphericalCamera sphere(geometry::SphereFrame::modified);
  const std::size_t n = input.current_points.size();
  Eigen::VectorXd error(static_cast<Eigen::Index>(2 * n));
  Eigen::VectorXd scale(static_cast<Eigen::Index>(2 * n));
  Eigen::MatrixXd L(static_cast<Eigen::Index>(2 * n), 6);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& x = input.current_points[i];
    const geometry::SphericalPoint s = sphere.coordinates(sphere.project_normalized(x));
    const geometry::SphericalPoint s_star = sphere.coordinates(sphere.project_normalized(input.desired_points[i]));
    const auto row = static_cast<Eigen::Index>(2 * i);
    error(row) = s.theta - s_star.theta;
    error(row + 1) = geometry::angle_difference(s.phi, s_star.phi);
    scale(row) = params_.spherical.lambda_theta;
    scale(row + 1) = params_.spherical.lambda_phi;
    // The point's distance from the centre: depth Z times the length of its ray (x, y, 1).
    const double distance = input.current_depths[i] * std::sqrt(1.0 + x.squaredNorm());
    L.middleRows<2>(row) = spherical_interaction_matrix(s, distance);
  }
  const Eigen::MatrixXd LJ = L * jacobian_;
  UnicycleCommand command;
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
      robot = -pseudo_inverse * scale.cwiseProduct(error);  // (b) ė = −Λ e
    } else {
      robot = -(pseudo_inverse * error).cwiseProduct(Eigen::Vector2d(params_.spherical.lambda_linear, params_.spherical.lambda_angular));  // (c)
    }
    command = detail::scale_into_bounds({robot.x(), robot.y()}, params_.max_linear_velocity,
                                        params_.max_angular_velocity);
  }
  return {command, error.norm(), false};
}

}  // namespace vsnav::control
