#pragma once

// Going round an obstacle by following an envelope of its boundary (THESIS §5, eq. 2.10): the boundary
// ξ_obs (a B-spline, whoever fitted it) is surrounded by the envelopes ξ₀ at d₀ (the path followed while
// going round) and ξ₊ at d₊ (inside it the obstacle is dangerous).

#include <Eigen/Core>
#include <string>

#include "vsnav/geometry/circumnavigation.hpp"
#include "vsnav/geometry/path_error.hpp"

namespace vsnav::control {

/// Which way the robot goes round an obstacle, seen from above (geometry's, shared with the laser module).
using geometry::Circumnavigation;

/// The distances of the two envelopes from the obstacle boundary; the defaults are geometry's, the same as the
/// laser module's EnvelopeDistances.
struct AvoidanceEnvelopes {
  double d0 = geometry::kDefaultEnvelopeD0;         //!< [m] envelope ξ₀ that the robot follows, > 0
  double d_plus = geometry::kDefaultEnvelopeDPlus;  //!< [m] envelope ξ₊ where the obstacle becomes dangerous, > d0
};

/// Throws ConfigError unless 0 < d0 < d_plus (finite); `key_path` prefixes the names.
void validate(const AvoidanceEnvelopes& envelopes, const std::string& key_path = "avoidance");

/// The same error seen from a path run the other way: δ → −δ, α → α ± π, χ → −χ.
geometry::PathError reversed(const geometry::PathError& error);

/// The error (δ_obs, α_obs, χ_obs) with respect to the boundary as the robot travels along it going round
/// in `direction`: the boundary error `boundary_error` (for the boundary's own parameter direction) is
/// reversed when needed, so that a clockwise robot has the boundary on its right (δ_obs > 0) and a
/// counter-clockwise one on its left (δ_obs < 0). Which way the boundary's parameter runs does not matter.
geometry::PathError boundary_error_along(const geometry::PathError& boundary_error, Circumnavigation direction);

/// The error (δ, α, χ) with respect to the envelope ξ₀ (eq. 2.10), from the boundary error of
/// `boundary_error_along`: ξ₀ is the curve at d₀ from the boundary on the robot's side, so
/// δ = δ_obs ∓ d₀, α = α_obs and χ = χ_obs / (1 ∓ d₀ χ_obs) (− for clockwise). That is eq. 2.10's
/// χ = 1/(r_obs + d₀) with r_obs the boundary's radius counted positive towards the obstacle: the envelope
/// of a convex obstacle turns with a radius larger by d₀. Where the boundary is concave towards the robot
/// with a radius below d₀ the envelope has a cusp; χ is then capped at ±1/(0.01 m) rather than infinite.
geometry::PathError envelope_error(const geometry::PathError& boundary_along, Circumnavigation direction, double d0);

/// The way round an obstacle on the goal's side (THESIS §5): the direction in which travelling along the
/// boundary at the robot's projection makes progress towards the goal, `goal_direction` (world frame, any
/// length; for line following, the line's direction). `boundary_tangent_angle` [rad] is the boundary's
/// direction at the projection and `boundary_lateral_distance` [m] the robot's signed distance from it
/// (> 0 left of that direction). An obstacle met head-on (the boundary within `head_on_tolerance` of
/// perpendicular to the goal direction: |cos| below it) gives no side; the robot's own sense of travel
/// (`robot_heading` [rad]) decides then, and if that is head-on too, `on_tie`.
Circumnavigation choose_circumnavigation(double boundary_tangent_angle, double boundary_lateral_distance,
                                         const Eigen::Vector2d& goal_direction, double robot_heading,
                                         Circumnavigation on_tie = Circumnavigation::counter_clockwise,
                                         double head_on_tolerance = 0.17);

}  // namespace vsnav::control
