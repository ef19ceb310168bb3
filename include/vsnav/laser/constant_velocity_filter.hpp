#pragma once

// A Kalman filter of a point moving at a constant velocity on the floor, observed in position (issue #23: one per
// tracked obstacle, as Cherubini, Spindler & Chaumette, IEEE T-ITS 2014, estimate obstacle velocities from the
// lidar). State x = (p_x, p_y, v_x, v_y) [m, m/s]; the velocity is driven by white acceleration noise.

#include <Eigen/Core>

namespace vsnav::laser {

struct ConstantVelocityNoise {
  double acceleration_sigma = 0.5;  //!< [m/s²] white acceleration of the point (people start, stop and turn), > 0
  double measurement_sigma = 0.05;  //!< [m] of each position coordinate measured, > 0
  double initial_speed_sigma = 1.0;  //!< [m/s] of each velocity coordinate before the second measurement, > 0
};

/// Throws ConfigError (`laser.tracking.noise.<name>`) for a value that is not finite and > 0.
void validate(const ConstantVelocityNoise& noise);

class ConstantVelocityFilter {
 public:
  /// At rest at `position`, its covariance the measurement's for the position and initial_speed_sigma² for the
  /// velocity.
  ConstantVelocityFilter(const Eigen::Vector2d& position, const ConstantVelocityNoise& noise);

  /// Moves the state `dt` [s] ≥ 0 ahead: p += v dt, the covariance grown by the acceleration noise.
  void predict(double dt);
  /// Corrects the state with a measured position [m].
  void update(const Eigen::Vector2d& measured);
  /// [1] the Mahalanobis distance of a measured position from the predicted one (innovation covariance).
  double mahalanobis(const Eigen::Vector2d& measured) const;

  Eigen::Vector2d position() const { return state_.head<2>(); }
  Eigen::Vector2d velocity() const { return state_.tail<2>(); }
  const Eigen::Matrix4d& covariance() const { return covariance_; }

 private:
  Eigen::Matrix2d innovation_covariance() const;

  ConstantVelocityNoise noise_;
  Eigen::Vector4d state_;
  Eigen::Matrix4d covariance_;
};

}  // namespace vsnav::laser
