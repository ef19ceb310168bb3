#include "vsnav/vision/brief.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "vsnav/error.hpp"

namespace vsnav::vision {
namespace {

struct TestPair {
  std::int8_t x1, y1, x2, y2;  // offsets from the keypoint [px], within ±S/2
};

// The G II pattern: both points of each test i.i.d. isotropic Gaussian with variance S²/25, clipped to the
// patch. A fixed seed makes every run (and every saved descriptor) comparable.
const std::array<TestPair, 8 * kBriefBytes>& brief_pattern() {
  static const auto pattern = [] {
    std::array<TestPair, 8 * kBriefBytes> tests{};
    std::mt19937 rng(20100905);  // the paper's ECCV date: any fixed value would do
    std::normal_distribution<double> gaussian(0.0, kBriefPatchSize / 5.0);
    const int half = kBriefPatchSize / 2 - 1;
    const auto draw = [&] {
      return static_cast<std::int8_t>(std::clamp(static_cast<int>(std::lround(gaussian(rng))), -half, half));
    };
    for (TestPair& t : tests) {
      t = {draw(), draw(), draw(), draw()};
    }
    return tests;
  }();
  return pattern;
}

class BriefFeatures final : public FeatureExtractor {
 public:
  BriefFeatures(int max_features, int fast_threshold) : max_features_(max_features), fast_threshold_(fast_threshold) {}

  std::string_view name() const override { return "brief"; }
  DescriptorType descriptor_type() const override { return DescriptorType::binary_hamming; }

 private:
  Features extract_checked(const cv::Mat& grey, const cv::Mat& mask) override {
    Features features;
    features.type = DescriptorType::binary_hamming;
    cv::FAST(grey, features.keypoints, fast_threshold_, true);
    if (!mask.empty()) {
      cv::KeyPointsFilter::runByPixelsMask(features.keypoints, mask);
    }
    if (max_features_ > 0) {
      cv::KeyPointsFilter::retainBest(features.keypoints, max_features_);
    }
    for (cv::KeyPoint& k : features.keypoints) {
      k.size = kBriefPatchSize;
      k.angle = -1.0f;  // upright: BRIEF assigns no orientation
    }
    cv::Mat smoothed;
    cv::GaussianBlur(grey, smoothed, cv::Size(9, 9), 2.0, 2.0, cv::BORDER_REFLECT_101);
    features.descriptors = compute_brief_descriptors(smoothed, features.keypoints);
    return features;
  }

  int max_features_;
  int fast_threshold_;
};

}  // namespace

cv::Mat compute_brief_descriptors(const cv::Mat& smoothed, std::vector<cv::KeyPoint>& keypoints) {
  if (smoothed.empty() || smoothed.type() != CV_8UC1) {
    throw InputError("compute_brief_descriptors: the image must be a non-empty 8-bit grey image");
  }
  const int margin = kBriefPatchSize / 2;
  std::erase_if(keypoints, [&](const cv::KeyPoint& k) {
    const int x = static_cast<int>(std::lround(k.pt.x));
    const int y = static_cast<int>(std::lround(k.pt.y));
    return x < margin || y < margin || x >= smoothed.cols - margin || y >= smoothed.rows - margin;
  });
  cv::Mat descriptors(static_cast<int>(keypoints.size()), kBriefBytes, CV_8U);
  const auto& pattern = brief_pattern();
  const auto step = static_cast<std::ptrdiff_t>(smoothed.step[0]);
  for (std::size_t i = 0; i < keypoints.size(); ++i) {
    const int x = static_cast<int>(std::lround(keypoints[i].pt.x));
    const int y = static_cast<int>(std::lround(keypoints[i].pt.y));
    const std::uint8_t* centre = smoothed.ptr<std::uint8_t>(y) + x;
    std::uint8_t* out = descriptors.ptr<std::uint8_t>(static_cast<int>(i));
    for (int byte = 0; byte < kBriefBytes; ++byte) {
      std::uint8_t bits = 0;
      for (int bit = 0; bit < 8; ++bit) {
        const TestPair& t = pattern[static_cast<std::size_t>(8 * byte + bit)];
        const bool less = centre[t.y1 * step + t.x1] < centre[t.y2 * step + t.x2];
        bits = static_cast<std::uint8_t>(bits | (less ? 1u << bit : 0u));
      }
      out[byte] = bits;
    }
  }
  return descriptors;
}

std::unique_ptr<FeatureExtractor> make_brief_features(int max_features, int fast_threshold) {
  return std::make_unique<BriefFeatures>(max_features, fast_threshold);
}

}  // namespace vsnav::vision
