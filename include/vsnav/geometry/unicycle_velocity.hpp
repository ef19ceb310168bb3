#pragma once

#include "vsnav/geometry/pose2.hpp"

namespace vsnav::geometry {

/// The velocity u = (υ, ω) of a differential-drive base: the unicycle's input (THESIS §5, eq. 2.9), what the
/// control laws compute, what the collision prediction extrapolates and what the navigator sends (`Command`).
struct UnicycleVelocity {
  double linear = 0.0;   //!< υ [m/s], > 0 forward
  double angular = 0.0;  //!< ω [rad/s], > 0 counter-clockwise
};

/// The pose reached from `world_T_robot` after `dt` [s] at the constant velocity `u`: unicycle_motion, the exact
/// solution of eq. 2.9, so a simulation's only approximation is the zero-order hold of its sampled controller.
/// Throws InputError for dt < 0 or a non-finite value.
Pose2 integrate_unicycle(const Pose2& world_T_robot, const UnicycleVelocity& u, double dt);

}  // namespace vsnav::geometry
