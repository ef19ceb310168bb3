#pragma once

// Textures the simulator generates from a seed: posters with rich structure at every scale (so that SIFT,
// ORB and the like find plenty of distinctive keypoints), and the low-contrast, non-repeating textures of
// walls and floors (so that a detector finds no false poster while a tracker still has context).

#include <cstdint>
#include <opencv2/core/mat.hpp>

namespace vsnav::sim {

/// A poster of `width_px` × `height_px` (8-bit grey): a framed picture of blobs, polygons, stripes, lines
/// and glyphs drawn at sizes from a third of the poster down to a few pixels, over multi-octave noise.
/// The same seed always gives the same image. Throws InputError unless both sizes are in [16, 4096].
cv::Mat make_procedural_poster(std::uint64_t seed, int width_px, int height_px);

/// Smooth multi-octave value noise, 8-bit grey with mean `mean` and amplitude about ±`amplitude` grey
/// levels, periodic in both directions (it tiles without seams). Features are no smaller than
/// `finest_cell_px` pixels. Throws InputError for sizes < 1 or a cell < 1 px.
cv::Mat make_value_noise(std::uint64_t seed, int rows, int cols, int finest_cell_px, double mean, double amplitude);

}  // namespace vsnav::sim
