#pragma once

// The homography between two images of a plane, from scratch: features of both, matches, robust
// homography, then (optionally) a dense ESM refinement over the reference region the inliers cover, which takes the
// feature-based estimate (~1 px of feature localization noise, amplified towards the image borders by
// the perspective) to sub-pixel accuracy. What `vsnav homography` runs.

#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>

#include "vsnav/vision/esm_tracker.hpp"
#include "vsnav/vision/feature_extractor.hpp"
#include "vsnav/vision/feature_matcher.hpp"
#include "vsnav/vision/robust_homography.hpp"

namespace vsnav::vision {

struct ImagePairParams {
  std::string features = "sift";  //!< extractor name (feature_names())
  FeatureParams feature_params;   //!< per image
  MatchParams matching;           //!< nearest neighbours, ratio test, cross-check
  RansacParams ransac;            //!< model and thresholds
  std::uint64_t seed = 1;         //!< RANSAC's random seed
  int min_inliers = 15;           //!< [1] fewer RANSAC inliers → no homography (chance agreements), ≥ 4
  bool refine_with_esm = true;    //!< refine RANSAC's homography by ESM over the inliers' bounding box
  EsmParams esm{.robust_cutoff = 4.685};  //!< the refinement's parameters: robust (Tukey), since REF may show
                                          //!< things off the plane (graf1's car) that CUR does not
};

struct ImagePairHomography {
  std::optional<HomographyEstimate> estimate;  //!< nothing when RANSAC found no model with min_inliers; else the final
                                               //!< homography (ESM-refined when esm_refined)
  bool esm_refined = false;  //!< the ESM refinement converged and passed its health check
  double esm_zncc = 0.0;     //!< [1] its ZNCC (0 when it did not run)
  int ref_keypoints = 0;     //!< [1]
  int cur_keypoints = 0;     //!< [1]
  int matches = 0;           //!< [1] putative matches after the ratio test (and cross-check)
  double features_ms = 0.0;  //!< [ms] feature extraction, both images
  double matching_ms = 0.0;  //!< [ms]
  double ransac_ms = 0.0;    //!< [ms] RANSAC with local optimization and refinement
  double esm_ms = 0.0;       //!< [ms] the dense refinement (template set-up included)
};

/// cur_H_ref between two 8-bit grey images. `camera` is required by the planar models. Throws InputError
/// for bad images or a missing camera, ConfigError for invalid params.
ImagePairHomography estimate_image_pair_homography(const cv::Mat& ref, const cv::Mat& cur, const ImagePairParams& params,
                                                   const std::optional<PlanarCamera>& camera = std::nullopt);

}  // namespace vsnav::vision
