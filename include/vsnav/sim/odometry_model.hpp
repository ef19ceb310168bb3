#pragma once

// Simulated wheel odometry: the measured velocities carry white noise and the systematic errors of a robot
// whose wheel radius and track width are not exactly what its software assumes, so the integrated pose
// drifts as a real robot's does (distance scaled, heading skewed on every turn, random walk on top).

#include <cstdint>
#include <random>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/sim/unicycle_motion.hpp"

namespace vsnav::sim {

struct OdometryConfig {
  double rate_hz = 50.0;             //!< [Hz] reading rate, > 0
  double v_sigma = 0.02;             //!< [m/s] standard deviation of the white noise on each measured υ, ≥ 0
  double w_sigma = 0.02;             //!< [rad/s] standard deviation of the white noise on each measured ω, ≥ 0
  double wheel_radius_error = 0.01;  //!< [1] relative error of the assumed wheel radius: υ and ω read (1 + e)× too large, (−0.5, 0.5)
  double track_width_error = 0.01;   //!< [1] relative error of the assumed track width: ω reads 1/(1 + e)× too large, (−0.5, 0.5)

  /// Throws InputError naming the field when a value is out of its range.
  void validate() const;
};

/// One odometry message: the velocity the wheels report and the pose integrated from them.
struct OdometryReading {
  double stamp = 0.0;               //!< [s] simulation time
  geometry::Pose2 odom_T_robot;     //!< pose in the odometry frame (the start pose is its origin)
  geometry::UnicycleVelocity velocity;        //!< measured (υ, ω)
};

/// The odometry of one robot: state is the integrated pose and the random stream.
class OdometryModel {
 public:
  /// Throws InputError for an invalid configuration.
  OdometryModel(const OdometryConfig& config, std::uint64_t seed);

  /// The reading after the robot moved at `true_velocity` for `dt` [s] ≥ 0, ending at time `stamp` [s].
  OdometryReading measure(const geometry::UnicycleVelocity& true_velocity, double dt, double stamp);

  /// The systematic part of the measurement: what the wheels report for `true_velocity`, before noise.
  geometry::UnicycleVelocity biased(const geometry::UnicycleVelocity& true_velocity) const;

  const geometry::Pose2& odom_T_robot() const { return odom_T_robot_; }
  const OdometryConfig& config() const { return config_; }

 private:
  OdometryConfig config_;
  std::mt19937_64 rng_;
  geometry::Pose2 odom_T_robot_;
};

}  // namespace vsnav::sim
