#pragma once

// Images with a known homography, for tests, benchmarks and the Chapter 1 evaluation when no real sequence
// is at hand: a procedural poster texture and views of it through a homography, rendered with 2×
// supersampling (so that a shrinking poster is not aliased) over a textured background, with optional
// Gaussian noise. Every random choice takes a seed.

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core/mat.hpp>

#include "vsnav/vision/poster_quad.hpp"

namespace vsnav::vision {

/// A poster-like 8-bit grey texture: a soft gradient, disks, boxes and strokes of random grey levels at
/// sizes from 3 to 45 px, lightly smoothed: corners and blobs for every kind of detector. Throws
/// InputError for a size below 16 px.
cv::Mat procedural_poster(int width, int height, std::uint64_t seed);

/// The view of `poster` through cur_H_poster (poster pixels → image pixels) on a width × height image over a
/// dimmed textured background, supersampled 2×, plus Gaussian noise of σ `noise` grey levels (seeded).
cv::Mat render_view(const cv::Mat& poster, const Eigen::Matrix3d& cur_H_poster, int width, int height, double noise,
                    std::uint64_t seed);

/// The poster's corners (the centres of its corner pixels) mapped by cur_H_poster.
Quad poster_corners_in_view(const cv::Mat& poster, const Eigen::Matrix3d& cur_H_poster);

}  // namespace vsnav::vision
