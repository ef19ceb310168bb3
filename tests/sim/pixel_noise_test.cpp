#include "vsnav/sim/pixel_noise.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>
#include <opencv2/core.hpp>

#include "vsnav/error.hpp"

namespace {

using vsnav::sim::scale_and_add_gaussian_noise;

// A mid-grey 480 × 640 frame with noise wide enough (σ = 20) that rounding to grey levels barely matters.
cv::Mat noisy_frame(std::uint64_t seed, double sigma = 20.0, int grey = 128) {
  cv::Mat image(480, 640, CV_8UC1, cv::Scalar(grey));
  scale_and_add_gaussian_noise(image, 1.0, sigma, seed);
  return image;
}

// Fraction of pixels within ±k σ of the mean grey.
double fraction_within(const cv::Mat& image, double mean, double bound) {
  int inside = 0;
  for (int v = 0; v < image.rows; ++v) {
    for (int u = 0; u < image.cols; ++u) {
      inside += std::abs(image.at<std::uint8_t>(v, u) - mean) <= bound ? 1 : 0;
    }
  }
  return static_cast<double>(inside) / static_cast<double>(image.total());
}

// Correlation between each pixel and its neighbour at (du, dv).
double neighbour_correlation(const cv::Mat& image, int du, int dv) {
  cv::Mat values;
  image.convertTo(values, CV_64F);
  values -= cv::mean(values)[0];
  const cv::Mat a = values(cv::Rect(0, 0, image.cols - du, image.rows - dv));
  const cv::Mat b = values(cv::Rect(du, dv, image.cols - du, image.rows - dv));
  return a.dot(b) / std::sqrt(a.dot(a) * b.dot(b));
}

TEST(PixelNoise, HasTheNormalDistributionsMassWithinOneTwoAndThreeSigma) {
  const cv::Mat image = noisy_frame(11);
  // A grey within ±k σ once rounded is a deviate within ±(k σ + ½); P(|Z| ≤ z) = erf(z / √2). Sampling error
  // of each fraction over 307 200 pixels ≤ 0.0009: the tolerances are 3 to 4 of those.
  const auto normal_mass = [](double bound) { return std::erf((bound + 0.5) / (20.0 * std::sqrt(2.0))); };
  EXPECT_NEAR(fraction_within(image, 128.0, 20.0), normal_mass(20.0), 0.003);  // 69.5 %
  EXPECT_NEAR(fraction_within(image, 128.0, 40.0), normal_mass(40.0), 0.002);  // 95.7 %
  EXPECT_NEAR(fraction_within(image, 128.0, 60.0), normal_mass(60.0), 0.0006);  // 99.75 %
  cv::Scalar mean, sigma;
  cv::meanStdDev(image, mean, sigma);
  EXPECT_NEAR(mean[0], 128.0, 0.15);  // σ/√N = 0.036
  EXPECT_NEAR(sigma[0], std::sqrt(400.0 + 1.0 / 12.0), 0.15);
}

TEST(PixelNoise, NeighbouringPixelsAlongRowsAndColumnsAreUncorrelated) {
  const cv::Mat image = noisy_frame(12);
  // Independent pixels: the sample correlation of 3 · 10^5 pairs is within 4 / √N ≈ 0.007 of 0.
  for (const auto& [du, dv] : {std::pair{1, 0}, std::pair{2, 0}, std::pair{3, 0}, std::pair{4, 0}, std::pair{0, 1},
                               std::pair{1, 1}}) {
    EXPECT_NEAR(neighbour_correlation(image, du, dv), 0.0, 0.007) << "offset " << du << ", " << dv;
  }
}

TEST(PixelNoise, HasAFlatSpectrumWithoutPeaks) {
  // A visible pattern (stripes, a period along the rows, a repeated block) is a peak in the power spectrum.
  // White noise has a flat one: each periodogram bin is σ² times an exponential variable of mean 1, so over the
  // 307 200 bins the largest is about ln(307 200) ≈ 12.6 times the mean; 20 leaves room for chance (a bin
  // exceeds it with probability e^-20 ≈ 2e-9). The mean power per ring of frequencies is flat to ±5 %.
  cv::Mat values;
  noisy_frame(13).convertTo(values, CV_32F);
  values -= cv::mean(values)[0];
  cv::Mat spectrum;
  cv::dft(values, spectrum, cv::DFT_COMPLEX_OUTPUT);
  std::vector<cv::Mat> parts;
  cv::split(spectrum, parts);
  cv::Mat power;
  cv::magnitude(parts[0], parts[1], power);
  power = power.mul(power);
  power.at<float>(0, 0) = 0.0f;  // the mean, removed above
  const double mean_power = cv::sum(power)[0] / (static_cast<double>(power.total()) - 1.0);
  double largest = 0.0;
  cv::minMaxLoc(power, nullptr, &largest);
  EXPECT_LT(largest / mean_power, 20.0);
  // Low, middle and high spatial frequencies (radius in cycles per image, folded), each about as strong.
  std::vector<double> ring_power(3, 0.0);
  std::vector<int> ring_bins(3, 0);
  for (int v = 0; v < power.rows; ++v) {
    for (int u = 0; u < power.cols; ++u) {
      const double fy = std::min(v, power.rows - v) / (0.5 * power.rows);
      const double fx = std::min(u, power.cols - u) / (0.5 * power.cols);
      const double radius = std::hypot(fx, fy);
      const int ring = radius < 0.33 ? 0 : (radius < 0.66 ? 1 : 2);
      ring_power[ring] += power.at<float>(v, u);
      ++ring_bins[ring];
    }
  }
  for (int ring = 0; ring < 3; ++ring) {
    EXPECT_NEAR(ring_power[ring] / ring_bins[ring] / mean_power, 1.0, 0.05) << "ring " << ring;
  }
}

TEST(PixelNoise, TheSeedFixesTheNoiseAndAnotherSeedChangesIt) {
  EXPECT_EQ(cv::norm(noisy_frame(5), noisy_frame(5), cv::NORM_INF), 0.0);
  cv::Mat differs;
  cv::compare(noisy_frame(5), noisy_frame(6), differs, cv::CMP_NE);
  EXPECT_GT(cv::countNonZero(differs), 0.8 * 640 * 480);
}

TEST(PixelNoise, ScalesByTheGainAndSaturatesAtBlackAndWhite) {
  cv::Mat image(4, 6, CV_8UC1, cv::Scalar(100));
  scale_and_add_gaussian_noise(image, 1.5, 0.0, 1);
  EXPECT_EQ(cv::countNonZero(image != 150), 0);
  const cv::Mat bright = noisy_frame(3, 40.0, 250);
  const cv::Mat dark = noisy_frame(3, 40.0, 5);
  double low = 0.0, high = 0.0;
  cv::minMaxLoc(bright, nullptr, &high);
  cv::minMaxLoc(dark, &low, nullptr);
  EXPECT_EQ(high, 255.0);
  EXPECT_EQ(low, 0.0);
}

TEST(PixelNoise, RejectsAColourImageAndANegativeSigma) {
  cv::Mat colour(4, 4, CV_8UC3);
  EXPECT_THROW(scale_and_add_gaussian_noise(colour, 1.0, 1.0, 1), vsnav::InputError);
  cv::Mat grey(4, 4, CV_8UC1);
  EXPECT_THROW(scale_and_add_gaussian_noise(grey, 1.0, -1.0, 1), vsnav::InputError);
}

}  // namespace
