#pragma once

// Private to the vision module: the input checks every FeatureExtractor::extract makes.

#include <opencv2/core/mat.hpp>

namespace vsnav::vision::detail {

/// Throws InputError unless `image` is a non-empty 8-bit grey image and `mask` is empty or an 8-bit image of
/// the same size.
void require_grey_image_and_mask(const cv::Mat& image, const cv::Mat& mask);

}  // namespace vsnav::vision::detail
