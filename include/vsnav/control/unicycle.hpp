#pragma once

// The differential-drive robot as a unicycle (THESIS §5, eq. 2.9): ẋ = υ cos θ, ẏ = υ sin θ, θ̇ = ω,
// and the velocity and acceleration limits a real base imposes on its commands.

#include <string>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/geometry/unicycle_velocity.hpp"

namespace vsnav::control {

/// What the base accepts. Each bound must be > 0; the defaults are those of a small indoor robot
/// (Pioneer class) and leave the thesis's υ = 0.2 m/s unconstrained.
struct VelocityLimits {
  double max_linear_speed = 0.7;          //!< [m/s] |υ| bound
  double max_angular_speed = 2.0;         //!< [rad/s] |ω| bound
  double max_linear_acceleration = 1.0;   //!< [m/s²] |υ̇| bound
  double max_angular_acceleration = 4.0;  //!< [rad/s²] |ω̇| bound
};

/// Throws ConfigError naming the first field out of its range (> 0, finite); `key_path` prefixes the name.
void validate(const VelocityLimits& limits, const std::string& key_path = "velocity_limits");

/// The command closest to `desired` that the base can execute `dt` [s] after executing `previous`: each
/// component is first bounded in speed, then its change from `previous` is bounded by acceleration·dt.
/// When the speed bound clips υ and ω by different factors the curvature ω/υ changes; that is what the
/// base would do, so the controller sees the same thing in simulation. Throws InputError for dt ≤ 0.
geometry::UnicycleVelocity limit_command(const geometry::UnicycleVelocity& desired, const geometry::UnicycleVelocity& previous,
                              const VelocityLimits& limits, double dt);

}  // namespace vsnav::control
