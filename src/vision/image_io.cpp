#include "vsnav/vision/image_io.hpp"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vsnav/error.hpp"

namespace vsnav::vision {

cv::Mat load_grey_image(const std::string& path, int min_side) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw InputError("image '" + path + "' does not exist (or is not a file)");
  }
  const cv::Mat image = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (image.empty()) {
    throw InputError("image '" + path + "' cannot be read: it is empty, corrupt or not in an image format OpenCV knows");
  }
  if (image.cols < min_side || image.rows < min_side) {
    throw InputError("image '" + path + "' is " + std::to_string(image.cols) + "×" + std::to_string(image.rows) +
                     " px; at least " + std::to_string(min_side) + " px on each side are needed");
  }
  return to_grey(image);
}

cv::Mat to_grey(const cv::Mat& frame) {
  if (frame.empty()) {
    throw InputError("the frame is empty");
  }
  cv::Mat eight_bit = frame;
  if (frame.depth() == CV_16U) {
    frame.convertTo(eight_bit, CV_8U, 1.0 / 257.0);
  } else if (frame.depth() != CV_8U) {
    throw InputError("the frame must have 8 or 16 bits per channel");
  }
  cv::Mat grey;
  switch (eight_bit.channels()) {
    case 1:
      grey = eight_bit.clone();
      break;
    case 3:
      cv::cvtColor(eight_bit, grey, cv::COLOR_BGR2GRAY);
      break;
    case 4:
      cv::cvtColor(eight_bit, grey, cv::COLOR_BGRA2GRAY);
      break;
    default:
      throw InputError("the frame must have 1, 3 or 4 channels (got " + std::to_string(eight_bit.channels()) + ")");
  }
  return grey;
}

}  // namespace vsnav::vision
