#pragma once

// Samson's path-following law (THESIS §5, eq. 2.11) on anything that reports a path error (δ, α, χ):
// a straight line, an obstacle's B-spline boundary, an envelope around it.

#include <string>

#include "vsnav/geometry/path_error.hpp"

namespace vsnav::control {

struct PathFollowingGains {
  double k = 1.0;  //!< [1/m] gain of eq. 2.11, > 0: how hard the lateral distance δ is corrected
};

/// Throws ConfigError unless k > 0 (finite); `key_path` prefixes the name.
void validate(const PathFollowingGains& gains, const std::string& key_path = "path_following");

/// ω = −υ (k δ + α + 2k sin α − χ cos α) (eq. 2.11) for the linear velocity υ ≠ 0 [m/s] (constant or a
/// profile). Sign conventions (geometry::PathError): δ > 0 left of the path direction, α = θ − θ_path,
/// χ > 0 for a left-turning path; on the path (δ = α = 0) it gives ω = υχ, the turn rate that keeps the
/// robot on it. Converges for υ > 0 from |α| < π/2 (tests pin it from random starts). [rad/s]
double path_following_omega(double linear_velocity, const geometry::PathError& error, const PathFollowingGains& gains);

}  // namespace vsnav::control
