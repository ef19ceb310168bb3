#pragma once

// Local features behind one interface, chosen by name (THESIS §3, Chapter 1's comparison). Images are 8-bit
// grey; keypoints and descriptors are OpenCV's types so that any OpenCV matcher takes them.

#include <cstdint>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace vsnav::vision {

/// How descriptors compare: float vectors by L2 distance, bit strings (CV_8U rows) by Hamming distance.
enum class DescriptorType { float_l2, binary_hamming };

/// The features of one image: keypoint i is described by row i of `descriptors`.
struct Features {
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  DescriptorType type = DescriptorType::float_l2;
  /// The sign (±1) of the Laplacian (trace of the Hessian) at each keypoint, for detectors that have it
  /// (SURF): a bright blob on a dark background never matches a dark one on a bright background, so the
  /// matcher compares only features of equal sign. Empty when the detector gives none.
  std::vector<std::int8_t> laplacian_sign;
};

struct FeatureParams {
  int max_features = 0;  //!< [1] keep at most this many of the strongest keypoints (0: the method's default), ≥ 0

  /// Throws ConfigError (`features.max_features`) when negative.
  void validate() const;
};

/// A detector + descriptor.
class FeatureExtractor {
 public:
  virtual ~FeatureExtractor() = default;

  /// The name it was made by (see feature_names()).
  virtual std::string_view name() const = 0;
  virtual DescriptorType descriptor_type() const = 0;

  /// Keypoints and descriptors of an 8-bit grey image, only where `mask` (8-bit, same size) is non-zero
  /// when one is given. Throws InputError for an empty or non-grey image or a mask of another size. An image
  /// with a side shorter than kSmallestFeatureImageSide has no features.
  Features extract(const cv::Mat& grey, const cv::Mat& mask = cv::Mat());

  /// [px] No method's descriptor window fits an image narrower than this (BRIEF's and ORB's patches are 48 and
  /// 31 px, SIFT's 16), and OpenCV's ORB, BRISK, AKAZE and MSER assert on images whose scale pyramids run out of
  /// pixels (1–2 px wide).
  static constexpr int kSmallestFeatureImageSide = 16;

 private:
  /// extract() on an input already checked and at least kSmallestFeatureImageSide on each side.
  virtual Features extract_checked(const cv::Mat& grey, const cv::Mat& mask) = 0;
};

/// The names make_feature_extractor accepts: "sift", "orb", "brisk", "akaze" (OpenCV's), "mser" (MSER regions
/// described with SIFT descriptors), "brief" (FAST + BRIEF, vsnav's own: brief.hpp), "surf" and "freak" (vsnav's own: surf.hpp, freak.hpp).
std::vector<std::string> feature_names();

/// The extractor called `name` (case-sensitive, see feature_names()). Throws InputError naming the
/// available ones for an unknown name.
std::unique_ptr<FeatureExtractor> make_feature_extractor(std::string_view name, const FeatureParams& params = {});

}  // namespace vsnav::vision
