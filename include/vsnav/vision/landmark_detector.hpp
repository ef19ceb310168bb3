#pragma once

// Finding the poster in a frame from scratch (THESIS §3): features of the frame matched against the
// reference's, a robust homography, the poster's corners. The reference is known in advance, so its
// features are computed once, at several scales: a poster seen far away (small) then still meets
// reference features of its own size, which is what makes a fast detector (ORB) as robust to scale as
// SIFT at a fraction of its time. The RANSAC estimate rests on keypoints located at their scale (a pixel
// or more at a coarse reference scale); ESM on the poster's pixels then refines it to sub-pixel accuracy,
// and its ZNCC health check rejects a wrong one. ESM's coarse pyramid levels are there for large
// displacements; on a poster only 30 px wide they hold a blob of a few pixels from which ESM diverges, so
// the refinement starts on the coarsest level where the poster is still esm_min_level_size_px across.
// Farther still (under ~30 px wide) keypoints fail: then a far-range search correlates shrunk copies of the
// reference poster with the frame (far_poster_search.hpp), and ESM refines and checks its candidates.

#include <Eigen/Core>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <vector>

#include "vsnav/vision/esm_tracker.hpp"
#include "vsnav/vision/far_poster_search.hpp"
#include "vsnav/vision/feature_extractor.hpp"
#include "vsnav/vision/feature_matcher.hpp"
#include "vsnav/vision/poster_quad.hpp"
#include "vsnav/vision/robust_homography.hpp"

namespace vsnav::vision {

struct DetectorParams {
  std::string features = "orb";  //!< extractor name (feature_names())
  FeatureParams feature_params{.max_features = 1500};  //!< per frame
  int reference_features_per_scale = 600;  //!< [1] strongest features kept per reference scale, ≥ 10
  std::vector<double> reference_scales{1.0, 0.7, 0.5, 0.35, 0.25};  //!< [1] scales of the reference model, each in (0, 1]
  MatchParams matching;   //!< nearest neighbours, ratio test, cross-check
  RansacParams ransac;    //!< model and thresholds of the robust homography
  int min_inliers = 15;   //!< [1] fewer RANSAC inliers → not detected, ≥ 4
  std::uint64_t seed = 1; //!< RANSAC's random seed, the same for every frame: a frame's detection does not
                          //!< depend on what was detected before
  bool refine_with_esm = true;  //!< refine the RANSAC homography with ESM on the poster and reject it when
                                //!< ESM reports it lost (ZNCC below esm.min_zncc)
  EsmParams esm;          //!< the refinement (used when refine_with_esm)
  double esm_min_level_size_px = 16.0;  //!< [px] the refinement uses no pyramid level of esm on which the poster
                                        //!< (√area of its image) is smaller than this: a far poster is refined on
                                        //!< the finer levels only, > 0
  FarSearchParams far_search;  //!< the far-range stage, run when the feature path finds nothing (needs
                               //!< refine_with_esm: only ESM's check accepts its candidates)

  /// Throws ConfigError naming the field (`detector.<field>`, or the nested struct's keys).
  void validate() const;
};

struct LandmarkDetection {
  Eigen::Matrix3d cur_H_ref = Eigen::Matrix3d::Identity();  //!< pixel homography reference → frame
  Quad corners;            //!< [px] the poster's corners in the frame
  int keypoints = 0;       //!< [1] features found in the frame
  int matches = 0;         //!< [1] putative matches after the ratio test
  int inliers = 0;         //!< [1] RANSAC inliers
  int iterations = 0;      //!< [1] RANSAC samples
  double rms_px = 0.0;     //!< [px] RMS transfer error of the inliers (of the RANSAC estimate)
  bool refined = false;    //!< whether cur_H_ref is ESM's refinement of the RANSAC estimate
  double zncc = 0.0;       //!< [1] ESM's ZNCC of the refined homography (0 when not refined)
  bool far_search = false; //!< found by the far-range search (keypoints … rms_px then describe the feature
                           //!< path that found nothing)
};

/// State: the reference model (multi-scale features, matcher index) and the ESM template. `detect` gives
/// the same answer for the same frame whatever ran before (RANSAC is reseeded from params.seed each call).
class LandmarkDetector {
 public:
  /// `reference`: 8-bit grey image of the poster at the goal; `ref_corners`: the poster in it [px].
  /// `camera` is needed by the planar RANSAC models (the camera's K and tilt). Throws InputError for a bad
  /// image or corners or a reference without features, ConfigError for invalid params.
  LandmarkDetector(const cv::Mat& reference, const Quad& ref_corners, const DetectorParams& params = {},
                   const std::optional<PlanarCamera>& camera = std::nullopt);

  /// The poster in `frame` (8-bit grey, InputError otherwise), or nothing when it is not found (too few
  /// matches or inliers, an implausible quadrilateral, ESM's refinement lost, and no far-search candidate
  /// that ESM accepts): a normal outcome.
  std::optional<LandmarkDetection> detect(const cv::Mat& frame);

  const Quad& reference_corners() const { return ref_corners_; }
  int reference_feature_count() const { return static_cast<int>(matcher_->reference().keypoints.size()); }

 private:
  // The ESM whose coarsest level still shows the poster of `cur_H_ref` esm_min_level_size_px across.
  EsmTracker& refinement_for(const Eigen::Matrix3d& cur_H_ref);
  // ESM's refinement of `cur_H_ref_guess` when it is tracked and plausible.
  std::optional<EsmResult> refine(const cv::Mat& frame, const Eigen::Matrix3d& cur_H_ref_guess);
  // The feature path: fills `detection`'s counts; true when it found the poster.
  bool detect_by_features(const cv::Mat& frame, LandmarkDetection& detection);

  DetectorParams params_;
  Quad ref_corners_;
  std::optional<PlanarCamera> camera_;
  std::unique_ptr<FeatureExtractor> extractor_;
  std::unique_ptr<FeatureMatcher> matcher_;
  // When params_.refine_with_esm: ESM on the first k + 1 pyramid levels of params_.esm at index k.
  std::vector<EsmTracker> esm_by_levels_;
  std::optional<FarPosterSearch> far_search_;  // engaged when far_search.enabled and refine_with_esm
};

}  // namespace vsnav::vision
