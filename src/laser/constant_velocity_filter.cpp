#include "vsnav/laser/constant_velocity_filter.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <string>

#include "vsnav/error.hpp"
#include "vsnav/laser/laser_parameters.hpp"

namespace vsnav::laser {

void validate(const ConstantVelocityNoise& noise) {
  constant_velocity_noise_parameters().validate(noise, "laser.tracking.noise");
}

ConstantVelocityFilter::ConstantVelocityFilter(const Eigen::Vector2d& position, const ConstantVelocityNoise& noise)
    : noise_(noise) {
  state_ << position, 0.0, 0.0;
  const double r = noise.measurement_sigma * noise.measurement_sigma;
  const double s = noise.initial_speed_sigma * noise.initial_speed_sigma;
  covariance_ = Eigen::Vector4d(r, r, s, s).asDiagonal();
}

void ConstantVelocityFilter::predict(double dt) {
  if (!(dt >= 0.0 && std::isfinite(dt))) {
    throw InputError("ConstantVelocityFilter::predict: dt must be finite and ≥ 0 s (got " + std::to_string(dt) + ")");
  }
  Eigen::Matrix4d transition = Eigen::Matrix4d::Identity();
  transition(0, 2) = dt;
  transition(1, 3) = dt;
  // Discrete white-noise acceleration: G = (dt²/2, dt) per axis, Q = G Gᵀ σ_a².
  const double q = noise_.acceleration_sigma * noise_.acceleration_sigma;
  const double dt2 = dt * dt;
  Eigen::Matrix4d process = Eigen::Matrix4d::Zero();
  for (int axis = 0; axis < 2; ++axis) {
    process(axis, axis) = 0.25 * dt2 * dt2 * q;
    process(axis, axis + 2) = process(axis + 2, axis) = 0.5 * dt2 * dt * q;
    process(axis + 2, axis + 2) = dt2 * q;
  }
  state_ = transition * state_;
  covariance_ = transition * covariance_ * transition.transpose() + process;
}

Eigen::Matrix2d ConstantVelocityFilter::innovation_covariance() const {
  const double r = noise_.measurement_sigma * noise_.measurement_sigma;
  return covariance_.topLeftCorner<2, 2>() + r * Eigen::Matrix2d::Identity();
}

void ConstantVelocityFilter::update(const Eigen::Vector2d& measured) {
  const Eigen::Matrix2d innovation = innovation_covariance();
  // K = P Hᵀ S⁻¹ with H = [I 0]: the covariance's first two columns times S⁻¹.
  const Eigen::Matrix<double, 4, 2> gain = innovation.ldlt().solve(covariance_.leftCols<2>().transpose()).transpose();
  state_ += gain * (measured - position());
  // Joseph form: stays symmetric and positive definite.
  Eigen::Matrix4d keep = Eigen::Matrix4d::Identity();
  keep.leftCols<2>() -= gain;
  const double r = noise_.measurement_sigma * noise_.measurement_sigma;
  covariance_ = keep * covariance_ * keep.transpose() + r * gain * gain.transpose();
}

double ConstantVelocityFilter::mahalanobis(const Eigen::Vector2d& measured) const {
  const Eigen::Vector2d innovation = measured - position();
  return std::sqrt(innovation.dot(innovation_covariance().ldlt().solve(innovation)));
}

}  // namespace vsnav::laser
