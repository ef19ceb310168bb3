#pragma once

// Fast, seeded Gaussian pixel noise for the simulated camera. Drawing a normal deviate per pixel with a
// general-purpose generator costs more than rendering the frame; here the deviates come from a table of
// 2^16 standard-normal quantiles indexed by a SplitMix64 stream, four pixels per 64-bit draw. Every pixel
// draws independently; the distribution is the normal one to the table's resolution (tails cut at 4.3 σ,
// probability 1.5e-5), rescaled to unit variance.

#include <cstdint>
#include <opencv2/core/mat.hpp>

namespace vsnav::sim {

/// An 8-bit grey image (in place) multiplied by `gain` [1] ≥ 0, plus zero-mean Gaussian noise of standard
/// deviation `sigma` [grey levels] ≥ 0, rounded to the nearest grey level and saturated to [0, 255] in one
/// pass. The same seed gives the same image. Throws InputError for another image type or a bad gain/sigma.
void scale_and_add_gaussian_noise(cv::Mat& image, double gain, double sigma, std::uint64_t seed);

}  // namespace vsnav::sim
