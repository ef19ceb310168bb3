#pragma once

// Private to the experiments module: the homography from point matches by the normalized DLT (Hartley),
// the simulated camera's stand-in for the vision module's estimator (which the experiments do not need:
// they know which corner is which).

#include <Eigen/Core>
#include <span>

namespace vsnav::experiments::detail {

/// H with to ∝ H from for every pair, from at least four matches in general position (least squares for
/// more). Scale and sign are arbitrary. Throws InputError for fewer than four matches or sizes that differ.
Eigen::Matrix3d homography_from_points(std::span<const Eigen::Vector2d> from, std::span<const Eigen::Vector2d> to);

}  // namespace vsnav::experiments::detail
