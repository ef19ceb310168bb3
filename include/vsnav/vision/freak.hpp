#pragma once

// FREAK (Alahi, Ortiz & Vandergheynst, CVPR 2012), written here because Debian's OpenCV lacks xfeatures2d.
//
// A retina-like sampling pattern: 43 receptive fields, a centre and 7 rings of 6 (adjacent rings offset by
// 30°), their radii shrinking geometrically towards the centre and each field's smoothing growing with its
// radius (box means on an integral image, the Gaussian kernels approximated as the paper's implementation
// does). Orientation: the mean of the local gradients (I(Pᵢ) − I(Pⱼ))·(Pᵢ − Pⱼ)/‖Pᵢ − Pⱼ‖ over pairs of fields
// symmetric about the centre. Descriptor: 512 of the 903 pair comparisons, chosen by the paper's learning
// procedure — pairs sorted by how close their mean bit is to ½ (highest variance), then kept greedily while
// their correlation with every pair kept so far stays below a threshold (raised when 512 are not reached).
// The order that procedure yields is coarse (outer fields) to fine, which is what a cascade of 128-bit
// stages exploits. The pairs are learned once per process on keypoints of procedural posters, from a fixed
// seed. Keypoints come from OpenCV's BRISK detector (multi-scale AGAST, as in the paper's evaluation).

#include <memory>

#include "vsnav/vision/feature_extractor.hpp"

namespace vsnav::vision {

inline constexpr int kFreakFields = 43;
inline constexpr int kFreakBytes = 64;  // 512 pairs

/// BRISK keypoints described by FREAK; what make_feature_extractor("freak") returns. `max_features` > 0
/// keeps the strongest keypoints.
std::unique_ptr<FeatureExtractor> make_freak_features(int max_features = 0);

}  // namespace vsnav::vision
