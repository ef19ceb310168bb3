#include "vsnav/vision/feature_matcher.hpp"

#include <opencv2/flann.hpp>
#include <string>

#include "vsnav/error.hpp"

namespace vsnav::vision {
namespace {

cv::Ptr<cv::DescriptorMatcher> make_matcher(MatcherKind kind, DescriptorType type) {
  if (kind == MatcherKind::brute_force) {
    return cv::BFMatcher::create(type == DescriptorType::binary_hamming ? cv::NORM_HAMMING : cv::NORM_L2);
  }
  if (type == DescriptorType::binary_hamming) {
    // LSH: 12 tables of 20-bit keys, multi-probe level 2 (FLANN's recommendation for binary descriptors).
    return cv::makePtr<cv::FlannBasedMatcher>(cv::makePtr<cv::flann::LshIndexParams>(12, 20, 2),
                                              cv::makePtr<cv::flann::SearchParams>(64));
  }
  // 4 randomized k-d trees, 64 leaves checked per query.
  return cv::makePtr<cv::FlannBasedMatcher>(cv::makePtr<cv::flann::KDTreeIndexParams>(4),
                                            cv::makePtr<cv::flann::SearchParams>(64));
}

}  // namespace

std::string_view to_string(MatcherKind kind) { return kind == MatcherKind::brute_force ? "brute-force" : "flann"; }

MatcherKind matcher_kind_from_string(std::string_view name) {
  if (name == "brute-force") {
    return MatcherKind::brute_force;
  }
  if (name == "flann") {
    return MatcherKind::flann;
  }
  throw InputError("unknown matcher '" + std::string(name) + "' (expected brute-force or flann)");
}

void MatchParams::validate() const {
  if (!(ratio > 0.0 && ratio <= 1.0)) {
    throw ConfigError("matching.ratio", "must lie in (0, 1] (got " + std::to_string(ratio) + ")");
  }
}

FeatureMatcher::FeatureMatcher(const Features& reference, const MatchParams& params)
    : reference_(reference), params_(params) {
  params_.validate();
  if (reference_.descriptors.empty() || reference_.keypoints.empty()) {
    throw InputError("feature matching: the reference has no features (is the reference image textured?)");
  }
  // FLANN's k-d trees need float descriptors.
  if (reference_.type == DescriptorType::float_l2 && reference_.descriptors.type() != CV_32F) {
    reference_.descriptors.convertTo(reference_.descriptors, CV_32F);
  }
  matcher_ = make_matcher(params_.matcher, reference_.type);
  matcher_->add(std::vector<cv::Mat>{reference_.descriptors});
  matcher_->train();
}

std::vector<cv::DMatch> FeatureMatcher::match(const Features& current) {
  if (current.keypoints.empty() || current.descriptors.empty()) {
    return {};
  }
  cv::Mat descriptors = current.descriptors;
  if (current.type == DescriptorType::float_l2 && descriptors.type() != CV_32F) {
    descriptors.convertTo(descriptors, CV_32F);
  }
  if (current.type != reference_.type || descriptors.cols != reference_.descriptors.cols ||
      descriptors.type() != reference_.descriptors.type()) {
    throw InputError("feature matching: the current descriptors differ in type or length from the reference's");
  }
  std::vector<std::vector<cv::DMatch>> nearest;
  matcher_->knnMatch(descriptors, nearest, 2);
  std::vector<cv::DMatch> kept;
  for (const auto& candidates : nearest) {
    if (candidates.empty()) {
      continue;
    }
    if (params_.ratio < 1.0 && candidates.size() >= 2 &&
        !(candidates[0].distance < params_.ratio * candidates[1].distance)) {
      continue;
    }
    kept.push_back(candidates[0]);
  }
  if (!params_.cross_check || kept.empty()) {
    return kept;
  }
  // Cross-check: the reference feature's own nearest neighbour among the current features must be the
  // query (exact search from the reference side: the current set changes every frame).
  const cv::Ptr<cv::BFMatcher> reverse =
      cv::BFMatcher::create(reference_.type == DescriptorType::binary_hamming ? cv::NORM_HAMMING : cv::NORM_L2);
  std::vector<cv::DMatch> backwards;
  reverse->match(reference_.descriptors, descriptors, backwards);
  std::vector<cv::DMatch> consistent;
  for (const cv::DMatch& m : kept) {
    if (backwards[static_cast<std::size_t>(m.trainIdx)].trainIdx == m.queryIdx) {
      consistent.push_back(m);
    }
  }
  return consistent;
}

}  // namespace vsnav::vision
