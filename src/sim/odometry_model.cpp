#include "vsnav/sim/odometry_model.hpp"

#include <cmath>
#include <string>

#include "vsnav/error.hpp"

namespace vsnav::sim {

namespace {

void require_odometry_setting(bool condition, const std::string& message) {
  if (!condition) {
    throw InputError("odometry configuration: " + message);
  }
}

}  // namespace

void OdometryConfig::validate() const {
  require_odometry_setting(rate_hz > 0.0 && std::isfinite(rate_hz), "rate_hz must be > 0");
  require_odometry_setting(v_sigma >= 0.0 && std::isfinite(v_sigma), "v_sigma must be ≥ 0 m/s");
  require_odometry_setting(w_sigma >= 0.0 && std::isfinite(w_sigma), "w_sigma must be ≥ 0 rad/s");
  require_odometry_setting(std::abs(wheel_radius_error) < 0.5, "wheel_radius_error must be in (-0.5, 0.5)");
  require_odometry_setting(std::abs(track_width_error) < 0.5, "track_width_error must be in (-0.5, 0.5)");
}

OdometryModel::OdometryModel(const OdometryConfig& config, std::uint64_t seed) : config_(config), rng_(seed) {
  config_.validate();
}

geometry::UnicycleVelocity OdometryModel::biased(const geometry::UnicycleVelocity& true_velocity) const {
  // Wheel speeds are measured as angular rates and turned into metres with the assumed radius r(1 + e_r);
  // ω divides their difference by the assumed track b(1 + e_b).
  const double radius_scale = 1.0 + config_.wheel_radius_error;
  return {radius_scale * true_velocity.linear, radius_scale / (1.0 + config_.track_width_error) * true_velocity.angular};
}

OdometryReading OdometryModel::measure(const geometry::UnicycleVelocity& true_velocity, double dt, double stamp) {
  std::normal_distribution<double> normal(0.0, 1.0);
  geometry::UnicycleVelocity measured = biased(true_velocity);
  measured.linear += config_.v_sigma * normal(rng_);
  measured.angular += config_.w_sigma * normal(rng_);
  odom_T_robot_ = geometry::integrate_unicycle(odom_T_robot_, measured, dt);
  return {stamp, odom_T_robot_, measured};
}

}  // namespace vsnav::sim
