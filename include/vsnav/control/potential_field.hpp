#pragma once

// The potential-field alternative to envelope following (THESIS §5, eqs. 2.16–2.19): model-free, it sums
// the repulsion of several obstacles at once; the goal task (path following, servoing) replaces the
// classical attractive force.

#include <span>
#include <string>

#include "vsnav/control/obstacle_envelope.hpp"
#include "vsnav/control/unicycle.hpp"

namespace vsnav::control {

/// Gains of eqs. 2.16–2.19 (the thesis leaves them open). With d₀ = 0.6 m, d₊ = 1.1 m the defaults drive
/// the robot at about υ = 0.2 m/s along ξ₀ and turn it at about 2 rad/s per radian of direction error
/// there; docs/control.md shows the sweep that chose them (clearance ≥ d₀ − 2 cm with smooth switching).
struct PotentialFieldGains {
  double k1 = 0.05;                    //!< [m³] gain of the (1/δ − 1/d₊)² term of U, > 0
  double k2 = 0.2;                     //!< [1/m] gain of the (δ − d₊)² term of U, > 0
  double k_linear = 1.0;               //!< k_υ [m/s per unit force], > 0
  double k_angular = 2.0;              //!< k_ω [m/s per unit force], > 0 (ω = k_ω/D_x F sin β)
  double control_point_offset = 0.2;   //!< D_x [m] distance of the controlled point ahead of the wheel axis, > 0
};

/// Throws ConfigError naming the first field that is not > 0; `key_path` prefixes the names.
void validate(const PotentialFieldGains& gains, const std::string& key_path = "potential_field");

/// U = ½ k₁ (1/δ − 1/d₊)² + ½ k₂ (δ − d₊)² for 0 < δ ≤ d₊, else 0 (eq. 2.16), δ = |δ_obs| [m].
double repulsive_potential(double obstacle_distance, double d_plus, const PotentialFieldGains& gains);

/// F = −∂U/∂δ = k₁ (1/δ − 1/d₊)/δ² − k₂ (δ − d₊) ≥ 0 for 0 < δ ≤ d₊, else 0 (eq. 2.17). Throws InputError
/// for δ ≤ 0 (the robot's reference point on the boundary).
double repulsive_force(double obstacle_distance, double d_plus, const PotentialFieldGains& gains);

/// β (eq. 2.18): the angle from the robot's heading to the direction the force pushes it, for the error
/// `boundary_along` of boundary_error_along. The pushed direction makes the angle σ(π/2)(1 − |δ_obs|/d₀)
/// with the boundary's direction of travel, away from the obstacle (σ = +1 clockwise, −1
/// counter-clockwise): straight away at contact, parallel on ξ₀, slightly inwards beyond it, so that ξ₀
/// attracts. β = σ(π/2)(1 − |δ_obs|/d₀) − α_obs; the thesis prints α ± …, its α counted the other way.
double force_direction(const geometry::PathError& boundary_along, Circumnavigation direction, double d0);

/// One obstacle as the repulsion sees it.
struct ObstacleError {
  geometry::PathError boundary_along;  //!< from boundary_error_along for `direction`
  Circumnavigation direction = Circumnavigation::counter_clockwise;  //!< the way round chosen for it
};

/// q̇_coll = Σ (k_υ F cos β, (k_ω/D_x) F sin β) over every obstacle within d₊ (eq. 2.19, the potentials of
/// several obstacles add up). Zero when none is.
geometry::UnicycleVelocity potential_field_command(std::span<const ObstacleError> obstacles, const AvoidanceEnvelopes& envelopes,
                                        const PotentialFieldGains& gains);

}  // namespace vsnav::control
