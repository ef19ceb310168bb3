#pragma once

// Robust homography estimation from putative matches (THESIS §2.1, Chapter 1): RANSAC over one of three
// models, with local optimization and a final nonlinear refinement of the transfer error.
//
//   full          4-point samples, normalized DLT; scores and refines a general homography.
//   planar        2-point samples of the constrained model (camera moving on the floor, vertical poster);
//                 scores and refines that model. Needs the camera's intrinsics and its tilt.
//   planar_refit  2-point samples (cheap, robust at high outlier ratios), but scoring, local optimization
//                 and refinement use a full homography: it survives a camera that is not quite level.

#include <Eigen/Core>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "vsnav/vision/point_match.hpp"

namespace vsnav::vision {

enum class HomographyModel { full, planar, planar_refit };

/// "full", "planar", "planar-refit".
std::string_view to_string(HomographyModel model);

/// The model named `name` ("full", "planar", "planar-refit"); throws InputError listing the names otherwise.
HomographyModel homography_model_from_string(std::string_view name);

/// What the 2-point models need to know about the camera: its intrinsic matrix K and how far its optical
/// axis is pitched down from the floor plane. The rays of both images are rotated by rotation_x(−tilt) to a
/// virtual level camera before the constrained model is fitted (THESIS §2.1).
struct PlanarCamera {
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();  //!< [px] intrinsic matrix (THESIS §2), same for both images
  double tilt_down = 0.0;                           //!< [rad] known pitch of the optical axis below level
};

struct RansacParams {
  HomographyModel model = HomographyModel::full;  //!< which model to sample, score and refine
  double inlier_threshold_px = 3.0;   //!< [px] a match is an inlier when its transfer error is below this, > 0
  double confidence = 0.999;          //!< [1] p of k = log(1 − p)/log(1 − wⁿ), in (0, 1)
  int max_iterations = 20000;         //!< [1] cap on the adaptive k, ≥ 1
  int local_optimization_rounds = 3;  //!< [1] refits on the inliers each time a better model is found, ≥ 0
  int refinement_iterations = 10;     //!< [1] Levenberg–Marquardt iterations of the final refinement, ≥ 0

  /// Throws ConfigError naming the field (`ransac.<field>`) and its allowed range.
  void validate() const;
};

/// The outcome of a successful estimation.
struct HomographyEstimate {
  Eigen::Matrix3d cur_H_ref = Eigen::Matrix3d::Identity();  //!< pixel homography, x_cur ∝ cur_H_ref x_ref
  std::vector<int> inliers;   //!< indices into the matches, increasing
  int iterations = 0;         //!< RANSAC samples drawn (degenerate ones included)
  double rms_px = 0.0;        //!< [px] RMS transfer error over the inliers
};

/// Estimates cur_H_ref from pixel matches. Nothing when fewer matches than the model's sample size (4 or
/// 2) are given, or no sample yields a model with at least that many inliers (with no real correspondence
/// this is the normal outcome, not an error). `camera` is required by the planar models (InputError
/// without it). Throws ConfigError for invalid params. Deterministic for a given `rng` state.
std::optional<HomographyEstimate> estimate_homography(std::span<const PointMatch> matches,
                                                      const RansacParams& params,
                                                      const std::optional<PlanarCamera>& camera,
                                                      std::mt19937_64& rng);

/// k = ⌈log(1 − p)/log(1 − wⁿ)⌉, the samples needed to draw one all-inlier sample of size n with
/// confidence p when a fraction w of the matches are inliers; `cap` when w = 0 or the ratio exceeds it.
int ransac_iterations_needed(double inlier_ratio, int sample_size, double confidence, int cap);

}  // namespace vsnav::vision
