#include "vsnav/vision/subpixel_refinement.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "support/random.hpp"
#include "vsnav/error.hpp"

namespace vsnav::vision {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using testutil::Rng;
using testutil::uniform;

// Band-limited random texture (white noise blurred over ~2 px), 8-bit, like a textured wall seen by a camera.
cv::Mat texture(std::uint64_t seed) {
  cv::Mat noise(200, 200, CV_32F);
  cv::RNG random(seed);
  random.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 2.0);
  cv::Mat grey;
  cv::normalize(noise, noise, 20.0, 235.0, cv::NORM_MINMAX);
  noise.convertTo(grey, CV_8U);
  return grey;
}

// The image moved by (dx, dy) [px]: the content at p in `image` is at p + (dx, dy) in the result.
cv::Mat shifted(const cv::Mat& image, double dx, double dy) {
  cv::Mat out;
  const cv::Mat move = (cv::Mat_<double>(2, 3) << 1, 0, dx, 0, 1, dy);
  cv::warpAffine(image, out, move, image.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  return out;
}

TEST(RefineMatch, RecoversASubPixelShiftFromAGuessOnThePixelGrid) {
  Rng rng(1);
  const cv::Mat from = texture(1);
  double error_sum = 0.0;
  const int trials = 50;
  for (int trial = 0; trial < trials; ++trial) {
    SCOPED_TRACE(trial);
    const double dx = uniform(rng, -1.5, 1.5);
    const double dy = uniform(rng, -1.5, 1.5);
    const cv::Mat to = shifted(from, dx, dy);
    const Eigen::Vector2d point(uniform(rng, 40.0, 160.0), uniform(rng, 40.0, 160.0));
    const Eigen::Vector2d guess = (point + Eigen::Vector2d(dx, dy)).array().round();
    const auto refined = refine_match(from, point, to, guess, RefineAxes::both);
    ASSERT_TRUE(refined.has_value());
    // The shifted image was interpolated once by the warp and is interpolated again by the refinement, and
    // rounded to 8 bits: a few hundredths of a pixel on average, rarely above a tenth.
    const double error = (*refined - (point + Eigen::Vector2d(dx, dy))).norm();
    EXPECT_LT(error, 0.15);
    error_sum += error;
  }
  EXPECT_LT(error_sum / trials, 0.05);
}

TEST(RefineMatch, AlongARowKeepsTheRowOfTheGuess) {
  const cv::Mat from = texture(2);
  const cv::Mat to = shifted(from, -7.3, 0.0);  // a disparity of 7.3 px
  const auto refined = refine_match(from, {100.0, 90.0}, to, {93.0, 90.0}, RefineAxes::row_only);
  ASSERT_TRUE(refined.has_value());
  EXPECT_NEAR(refined->x(), 92.7, 0.1);
  EXPECT_EQ(refined->y(), 90.0);
}

TEST(RefineMatch, GivesNothingForAWrongGuessAFlatPatchOrAPatchOffTheImage) {
  const cv::Mat from = texture(3);
  const cv::Mat to = shifted(from, 0.4, 0.0);
  // 6 px off: the best shift lies on the edge of the ±2 px search.
  EXPECT_FALSE(refine_match(from, {100.0, 100.0}, to, {106.0, 100.0}, RefineAxes::both).has_value());
  const cv::Mat flat(200, 200, CV_8U, cv::Scalar(128));
  EXPECT_FALSE(refine_match(flat, {100.0, 100.0}, flat, {100.0, 100.0}, RefineAxes::both).has_value());
  EXPECT_FALSE(refine_match(from, {2.0, 100.0}, to, {2.0, 100.0}, RefineAxes::both).has_value());
  EXPECT_FALSE(refine_match(from, {100.0, 100.0}, to, {196.0, 100.0}, RefineAxes::row_only).has_value());
}

TEST(RefineMatch, RejectsColourImagesAndBadParams) {
  const cv::Mat grey = texture(4);
  const cv::Mat colour(200, 200, CV_8UC3);
  EXPECT_THAT([&] { refine_match(grey, {100, 100}, colour, {100, 100}, RefineAxes::both); },
              ThrowsMessage<InputError>(HasSubstr("8-bit grey")));
  EXPECT_THAT([&] { SubpixelParams{.half_window = 0}.validate(); },
              ThrowsMessage<ConfigError>(HasSubstr("stereo_odometry.subpixel.half_window")));
  EXPECT_THAT([&] { SubpixelParams{.search_px = 11}.validate(); },
              ThrowsMessage<ConfigError>(HasSubstr("stereo_odometry.subpixel.search_px")));
}

}  // namespace
}  // namespace vsnav::vision
