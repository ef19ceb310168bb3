// Image files into the landmark detector (vision/image_io.hpp, vision/landmark_detector.hpp): the bytes are
// written to a file and read as a user's frame would be (load_grey_image: any format OpenCV decodes, any
// depth and channel count), then searched for the poster. InputError is the only refusal; a frame without
// the poster is a normal "not found".

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "fuzz_support.hpp"
#include "vsnav/error.hpp"
#include "vsnav/vision/image_io.hpp"
#include "vsnav/vision/landmark_detector.hpp"
#include "vsnav/vision/synthetic_views.hpp"

namespace {

vsnav::vision::LandmarkDetector& detector() {
  // A 96 × 72 poster in the middle of a 160 × 120 reference: small, so that each input runs fast.
  static vsnav::vision::LandmarkDetector instance = [] {
    cv::Mat reference(120, 160, CV_8UC1, cv::Scalar(128));
    vsnav::vision::procedural_poster(96, 72, 7).copyTo(reference(cv::Rect(32, 24, 96, 72)));
    const vsnav::vision::Quad corners{Eigen::Vector2d(32, 24), Eigen::Vector2d(128, 24), Eigen::Vector2d(128, 96),
                                      Eigen::Vector2d(32, 96)};
    return vsnav::vision::LandmarkDetector(reference, corners);
  }();
  return instance;
}

const std::string& image_path() {
  static const std::string path =
      (std::filesystem::temp_directory_path() / ("vsnav_image_fuzz_" + std::to_string(getpid()))).string();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream file(image_path(), std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  cv::Mat frame;
  try {
    frame = vsnav::vision::load_grey_image(image_path());
  } catch (const vsnav::InputError&) {
    return 0;
  }
  (void)detector().detect(frame);
  return 0;
}
