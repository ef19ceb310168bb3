#pragma once

// The robot's true motion: a unicycle (THESIS §5: ẋ = υ cos θ, ẏ = υ sin θ, θ̇ = ω) whose commands are
// clamped to what its motors can do.

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/geometry/unicycle_velocity.hpp"

namespace vsnav::sim {

/// What the robot's motors can do.
struct MotionLimits {
  double max_speed = 0.4;                     //!< [m/s] |υ| limit, > 0
  double max_turn_rate = 1.0471975511965976;  //!< [rad/s] |ω| limit (60°/s), > 0

  /// Throws InputError naming the field when a value is out of its range.
  void validate() const;
};

/// The command the motors execute: each component clamped to its limit. Non-finite commands throw InputError.
geometry::UnicycleVelocity clamp_velocity(const geometry::UnicycleVelocity& command, const MotionLimits& limits);

}  // namespace vsnav::sim
