#pragma once

// Matching current-image features against a fixed set of reference features (THESIS §3): nearest
// neighbours by L2 (float descriptors) or Hamming distance (binary ones), exhaustively or through FLANN
// (randomized k-d trees for float descriptors, LSH for binary ones), filtered by Lowe's ratio test and,
// optionally, a cross-check. Exhaustive binary matching is our own: exact, with the FREAK cascade's early
// exit (a candidate is dropped once its distance over the first 128-bit stages reaches the second-best).
// Features that carry the sign of the Laplacian (SURF) are compared only with features of the same sign,
// as in the SURF paper: two indexes, half the comparisons.

#include <cstdint>
#include <opencv2/core/types.hpp>
#include <opencv2/features2d.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "vsnav/vision/feature_extractor.hpp"

namespace vsnav::vision {

enum class MatcherKind {
  brute_force,  //!< exact nearest neighbours
  flann,        //!< approximate: k-d trees (float) or LSH (binary), built once on the reference
};

/// "brute-force", "flann".
std::string_view to_string(MatcherKind kind);
/// Throws InputError listing the names for an unknown one.
MatcherKind matcher_kind_from_string(std::string_view name);

struct MatchParams {
  MatcherKind matcher = MatcherKind::brute_force;  //!< exact or approximate search
  double ratio = 0.8;        //!< [1] Lowe's test: keep a match when d₁ < ratio · d₂, in (0, 1]; 1 disables it
  bool cross_check = false;  //!< keep a match only when the reference feature's nearest current feature is it

  /// Throws ConfigError (`matching.ratio`) for a ratio outside (0, 1].
  void validate() const;
};

/// The reference side, indexed once. In every returned cv::DMatch, queryIdx is the current feature and
/// trainIdx the reference feature.
class FeatureMatcher {
 public:
  /// Throws InputError when `reference` has no descriptors, ConfigError for invalid params.
  FeatureMatcher(const Features& reference, const MatchParams& params = {});

  /// Matches of `current` (same descriptor type and length as the reference; InputError otherwise).
  /// Empty when `current` has no features.
  std::vector<cv::DMatch> match(const Features& current);

  const Features& reference() const { return reference_; }

 private:
  Features reference_;
  MatchParams params_;
  // A searchable part of the reference: all of it, or the features of one sign of the Laplacian.
  struct Index {
    std::vector<int> rows;                   // reference rows it holds
    cv::Mat descriptors;                     // those rows
    cv::Ptr<cv::DescriptorMatcher> matcher;  // OpenCV's search; null for exhaustive binary matching
    std::vector<std::uint64_t> packed;       // exhaustive binary matching: the rows in zero-padded 64-bit words
  };
  int words_ = 0;               // 64-bit words per binary descriptor
  std::vector<Index> indexes_;  // one; or two, [0] negative and [1] positive Laplacian
};

}  // namespace vsnav::vision
