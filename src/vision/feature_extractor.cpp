#include "vsnav/vision/feature_extractor.hpp"

#include <algorithm>
#include <opencv2/features2d.hpp>
#include <string>

#include "vsnav/error.hpp"
#include "vsnav/vision/brief.hpp"
#include "vsnav/vision/freak.hpp"
#include "vsnav/vision/surf.hpp"
#include "vsnav/vision/vision_parameters.hpp"

namespace vsnav::vision {

Features FeatureExtractor::extract(const cv::Mat& grey, const cv::Mat& mask) {
  if (grey.empty()) {
    throw InputError("feature extraction: the image is empty");
  }
  if (grey.type() != CV_8UC1) {
    throw InputError("feature extraction: the image must be 8-bit single-channel (grey)");
  }
  if (!mask.empty() && (mask.size() != grey.size() || mask.type() != CV_8UC1)) {
    throw InputError("feature extraction: the mask must be 8-bit and the size of the image");
  }
  if (std::min(grey.rows, grey.cols) < kSmallestFeatureImageSide) {
    Features none;
    none.type = descriptor_type();
    return none;
  }
  return extract_checked(grey, mask);
}

namespace {

// OpenCV's own detector-descriptors (SIFT, ORB, BRISK, AKAZE): one object does both. `retain` > 0 keeps only
// that many of the strongest keypoints, for the methods that have no such option of their own.
class OpenCvFeatures final : public FeatureExtractor {
 public:
  OpenCvFeatures(std::string name, cv::Ptr<cv::Feature2D> method, DescriptorType type, int retain = 0)
      : name_(std::move(name)), method_(std::move(method)), type_(type), retain_(retain) {}

  std::string_view name() const override { return name_; }
  DescriptorType descriptor_type() const override { return type_; }

 private:
  Features extract_checked(const cv::Mat& grey, const cv::Mat& mask) override {
    Features features;
    features.type = type_;
    if (retain_ > 0) {
      method_->detect(grey, features.keypoints, mask);
      cv::KeyPointsFilter::retainBest(features.keypoints, retain_);
      method_->compute(grey, features.keypoints, features.descriptors);
    } else {
      method_->detectAndCompute(grey, mask, features.keypoints, features.descriptors);
    }
    return features;
  }

  std::string name_;
  cv::Ptr<cv::Feature2D> method_;
  DescriptorType type_;
  int retain_;
};

// MSER regions (a detector only) described by SIFT at each region's centre and size, as the thesis's
// comparison pairs them. MSER gives no orientation: the descriptors are upright.
class MserSiftFeatures final : public FeatureExtractor {
 public:
  explicit MserSiftFeatures(int max_features) : max_features_(max_features) {}

  std::string_view name() const override { return "mser"; }
  DescriptorType descriptor_type() const override { return DescriptorType::float_l2; }

 private:
  Features extract_checked(const cv::Mat& grey, const cv::Mat& mask) override {
    Features features;
    features.type = DescriptorType::float_l2;
    mser_->detect(grey, features.keypoints, mask);
    for (cv::KeyPoint& k : features.keypoints) {
      k.angle = 0.0f;
      k.octave = 0;
    }
    if (max_features_ > 0) {
      cv::KeyPointsFilter::retainBest(features.keypoints, max_features_);
    }
    sift_->compute(grey, features.keypoints, features.descriptors);
    return features;
  }

  int max_features_;
  cv::Ptr<cv::MSER> mser_ = cv::MSER::create();
  cv::Ptr<cv::SIFT> sift_ = cv::SIFT::create();
};

}  // namespace

void FeatureParams::validate() const {
  feature_parameters().validate(*this, "features");
}

std::vector<std::string> feature_names() { return {"sift", "orb", "brisk", "akaze", "mser", "brief", "surf", "freak"}; }

std::unique_ptr<FeatureExtractor> make_feature_extractor(std::string_view name, const FeatureParams& params) {
  params.validate();
  const int n = params.max_features;
  if (name == "sift") {
    return std::make_unique<OpenCvFeatures>("sift", cv::SIFT::create(n), DescriptorType::float_l2);
  }
  if (name == "orb") {
    return std::make_unique<OpenCvFeatures>("orb", cv::ORB::create(n > 0 ? n : 500), DescriptorType::binary_hamming);
  }
  if (name == "brisk") {
    return std::make_unique<OpenCvFeatures>("brisk", cv::BRISK::create(), DescriptorType::binary_hamming, n);
  }
  if (name == "akaze") {
    return std::make_unique<OpenCvFeatures>("akaze", cv::AKAZE::create(), DescriptorType::binary_hamming, n);
  }
  if (name == "mser") {
    return std::make_unique<MserSiftFeatures>(n);
  }
  if (name == "brief") {
    return make_brief_features(n > 0 ? n : 1000);
  }
  if (name == "surf") {
    return make_surf_features(SurfParams{.max_features = n});
  }
  if (name == "freak") {
    return make_freak_features(n);
  }
  std::string available;
  for (const std::string& known : feature_names()) {
    available += (available.empty() ? "" : ", ") + known;
  }
  throw InputError("unknown features '" + std::string(name) + "' (available: " + available + ")");
}

}  // namespace vsnav::vision
