#pragma once

#include <opencv2/core/mat.hpp>
#include <string>

namespace vsnav::vision {

/// Smallest image side [px] the vision functions accept from a file: below it no feature or template
/// fits.
inline constexpr int kMinImageSide = 32;

/// Reads an image file as 8-bit grey (colour is converted). Throws InputError saying what is wrong: the
/// file does not exist, cannot be decoded (corrupt or not an image), or is smaller than `min_side` px on a
/// side.
cv::Mat load_grey_image(const std::string& path, int min_side = kMinImageSide);

/// An 8-bit grey copy of a frame from a camera or video (grey, BGR or BGRA, 8 or 16 bits). Throws
/// InputError for an empty frame or another layout.
cv::Mat to_grey(const cv::Mat& frame);

}  // namespace vsnav::vision
