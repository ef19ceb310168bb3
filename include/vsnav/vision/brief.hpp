#pragma once

// BRIEF (Calonder, Lepetit, Strecha & Fua, ECCV 2010), written here because Debian's OpenCV lacks
// xfeatures2d. The descriptor of a keypoint is 256 binary intensity tests τ(p; x, y) = [p(x) < p(y)] on an
// S × S = 48 × 48 patch of the image smoothed by a 9 × 9 Gaussian of σ = 2; the test locations are the
// paper's G II pattern, (x, y) i.i.d. Gaussian(0, S²/25), clipped to the patch, drawn once from a fixed
// seed. Keypoints come from FAST (OpenCV's detector, ranked by score). BRIEF is neither rotation nor scale
// invariant by design: it is fast and discriminative for small in-plane rotations (≲ 15°) and scale
// changes, as the paper reports.

#include <memory>
#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>
#include <vector>

#include "vsnav/vision/feature_extractor.hpp"

namespace vsnav::vision {

inline constexpr int kBriefPatchSize = 48;   //!< [px] S, the side of the tested patch
inline constexpr int kBriefBytes = 32;       //!< 256 tests

/// BRIEF descriptors of `keypoints` on `smoothed` (8-bit grey, already smoothed by the 9 × 9, σ = 2
/// Gaussian). Keypoints whose patch leaves the image are removed from `keypoints`; row i of the result
/// (CV_8U, 32 bytes) describes keypoint i of what remains.
cv::Mat compute_brief_descriptors(const cv::Mat& smoothed, std::vector<cv::KeyPoint>& keypoints);

/// FAST keypoints (threshold `fast_threshold`, non-maximum suppression, the `max_features` highest scores
/// when > 0) described by BRIEF. What make_feature_extractor("brief") returns.
std::unique_ptr<FeatureExtractor> make_brief_features(int max_features = 1000, int fast_threshold = 20);

}  // namespace vsnav::vision
