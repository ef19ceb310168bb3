#pragma once

namespace vsnav::geometry {

/// The velocity u = (υ, ω) of a differential-drive base: the unicycle's input (THESIS §5, eq. 2.9), what the
/// control laws compute, what the collision prediction extrapolates and what the navigator sends (`Command`).
struct UnicycleVelocity {
  double linear = 0.0;   //!< υ [m/s], > 0 forward
  double angular = 0.0;  //!< ω [rad/s], > 0 counter-clockwise
};

}  // namespace vsnav::geometry
