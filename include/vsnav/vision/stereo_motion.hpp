#pragma once

// The pose step of stereo visual odometry (THESIS Appendix B.6): given features followed around a circle of
// two consecutive rectified stereo pairs, the left camera's motion between the pairs. The points are
// triangulated from the previous pair (eq. B.36), transformed by the unknown motion q = (r, t) and
// reprojected into the current left and right images (eq. B.37–B.38); q minimizes the sum of squared
// reprojection errors (eq. B.39) by Gauss–Newton, JᵀJ δq = −Jᵀe. Outliers are rejected by RANSAC over
// 3-point minimal samples: each sample's hypothesis comes from the closed-form absolute orientation of its
// three points triangulated in both pairs (Umeyama), polished by Gauss–Newton on the sample's 12 residuals.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <random>
#include <span>
#include <vector>

#include "vsnav/vision/stereo_rig.hpp"

namespace vsnav::vision {

/// One feature seen in all four images of two stereo pairs, the previous (reference) one and the current one [px].
struct StereoCorrespondence {
  Eigen::Vector2d prev_left = Eigen::Vector2d::Zero();
  Eigen::Vector2d prev_right = Eigen::Vector2d::Zero();
  Eigen::Vector2d cur_left = Eigen::Vector2d::Zero();
  Eigen::Vector2d cur_right = Eigen::Vector2d::Zero();
};

/// The left camera's motion since the previous stereo pair.
struct StereoMotion {
  Eigen::Isometry3d prev_T_cur = Eigen::Isometry3d::Identity();  //!< pose of the current left optical frame (x right, y down, z forward) in the previous one
  int inliers = 0;     //!< correspondences consistent with the motion
  double rms_px = 0.0;  //!< [px] RMS reprojection error of the inliers in the current left and right images
};

struct StereoRansacParams {
  double inlier_threshold_px = 2.5;  //!< [px] inlier when the reprojection error is below this in both current images (it carries the previous pair's triangulation error too), > 0
  double confidence = 0.999;         //!< [1] p of the adaptive sample count k = log(1 − p)/log(1 − w³), in (0, 1)
  int max_iterations = 300;          //!< [1] cap on the number of 3-point samples, ≥ 1
  int gauss_newton_iterations = 10;  //!< [1] Gauss–Newton iterations of the final refinement on all inliers, ≥ 1
  int min_inliers = 15;              //!< [1] fewer inliers than this is a failed estimate, ≥ 3

  /// Throws ConfigError naming the field (`stereo_odometry.ransac.<field>`) and its allowed range.
  void validate() const;
};

/// Buffers that estimate_stereo_motion reuses from call to call, so that once they have grown to the largest
/// input seen it allocates nothing. Their contents are the last call's and of no use to callers.
struct StereoMotionScratch {
  std::vector<Eigen::Vector3d> prev_points;  // triangulated in the previous pair
  std::vector<Eigen::Vector3d> cur_points;   // triangulated in the current pair
  std::vector<int> usable;                   // correspondences with a positive disparity in both pairs
  std::vector<int> inliers;
  std::vector<int> best_inliers;
};

/// The motion that best explains `correspondences`, or nothing when there are fewer than `min_inliers` usable
/// ones (positive disparity in both pairs), no sample reaches `min_inliers` inliers, or the inliers do not
/// determine the six degrees of freedom (all on one line, say). Throws ConfigError for invalid params.
/// Deterministic for a given `rng` state.
std::optional<StereoMotion> estimate_stereo_motion(std::span<const StereoCorrespondence> correspondences,
                                                   const StereoRig& rig, const StereoRansacParams& params,
                                                   std::mt19937_64& rng, StereoMotionScratch& scratch);

}  // namespace vsnav::vision
