#pragma once

// The homography models a RANSAC draws from (THESIS §2, §2.1): their minimal and least-squares solvers and
// the final nonlinear refinement of the transfer error. Every function returns `cur_H_ref`, the map
// x_cur ∝ cur_H_ref x_ref, in the coordinates of the matches it was given.

#include <Eigen/Core>
#include <optional>
#include <span>

#include "vsnav/vision/point_match.hpp"

namespace vsnav::vision {

/// The normalized DLT (Hartley): both point sets translated to their centroid and scaled to a mean
/// distance of √2, the 2N×9 system solved in the least-squares sense, the result denormalized and scaled
/// to unit Frobenius norm. Needs ≥ 4 matches; nothing when they are degenerate (three collinear, repeated
/// points) or the solution is singular.
std::optional<Eigen::Matrix3d> fit_full_homography(std::span<const PointMatch> matches);

/// The constrained homography of THESIS §2.1 for a level camera moving on the floor and a vertical plane:
/// H = [[h11, 0, h13], [0, h22, 0], [h31, 0, h33]]. `matches` are in normalized coordinates of level
/// cameras (K⁻¹ applied, a known tilt removed). Each match gives the two rows
///   [0, 0, −y₁z₂, x₁y₂, z₁y₂] · h_r = 0   and   [x₁z₂, z₁z₂, 0, −x₁x₂, −z₁x₂] · h_r = 0
/// of x₂ × (H x₁) = 0 with h_r = (h11, h13, h22, h31, h33); the stacked system is solved by the smallest
/// eigenvector of AᵀA. Two matches suffice. Nothing when the sample is degenerate (the null space is not
/// one-dimensional) or h22 vanishes. The result is scaled so that h22 = 1 (its Euclidean scale, §2.1).
std::optional<Eigen::Matrix3d> fit_planar_homography(std::span<const PointMatch> matches);

/// Which entries a refinement may change.
enum class HomographyForm {
  full,    //!< all eight ratios (h33 = 1 after scaling)
  planar,  //!< h11, h13, h31, h33 with h22 = 1 and the four zeros of §2.1 kept
};

/// Levenberg–Marquardt on the one-sided transfer error Σ‖x_cur − π(H x_ref)‖² over the given matches,
/// starting from `cur_H_ref` (scaled so that the kept entry, h33 or h22, is 1). Stops after
/// `max_iterations` or when the step no longer lowers the error by 1e-12 relative. Returns the refined
/// homography; the start when it cannot be improved. Throws InputError for an `initial` whose
/// normalizing entry is zero or for a planar `form` when `initial` lacks the planar form.
Eigen::Matrix3d refine_homography(const Eigen::Matrix3d& cur_H_ref, std::span<const PointMatch> matches,
                                  HomographyForm form, int max_iterations = 10);

/// ‖x_cur − π(H x_ref)‖², or +∞ when x_ref maps to (near) the line at infinity.
double transfer_error_squared(const Eigen::Matrix3d& cur_H_ref, const PointMatch& match);

}  // namespace vsnav::vision
