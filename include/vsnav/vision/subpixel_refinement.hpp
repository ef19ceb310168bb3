#pragma once

// Sub-pixel refinement of a feature match by patch comparison. Keypoint detectors place points on their
// pyramid level's pixel grid (ORB at level k: multiples of 1.2ᵏ px), and a stereo depth from a disparity
// of 10–30 px is only as good as that disparity: refining each match against the patch around the point it
// comes from turns grid-quantized matches into ones good to a few hundredths of a pixel, as stereo odometry
// pipelines do (libviso2, KLT). The patch of the first image is sampled around the exact point; the zero-mean
// SSD of the second image's patch is minimized first over integer shifts of the guess (which rejects a guess
// that is not near a minimum), then to sub-pixel precision by inverse-compositional Lucas–Kanade.

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <optional>

namespace vsnav::vision {

/// The largest SubpixelParams the refinement's fixed buffers hold [px].
inline constexpr int kMaxSubpixelHalfWindow = 15;
inline constexpr int kMaxSubpixelSearch = 10;

struct SubpixelParams {
  int half_window = 4;  //!< [px] the patch is (2·half_window + 1)² pixels, in [1, 15]
  int search_px = 2;    //!< [px] integer shifts of the guess tried along each searched axis, in [1, 10]

  /// Throws ConfigError naming the field (`stereo_odometry.subpixel.<field>`) and its allowed range.
  void validate() const;
};

/// Along which axes the match may move.
enum class RefineAxes { row_only, both };

/// The point of `to` whose patch best matches the patch of `from` around `from_point` [px], searched around
/// `to_guess` [px] (with `row_only`: along the guess's row, which it keeps; for a rectified pair pass the
/// left point's row). Nothing when a patch leaves an image, the images are textureless there, or the best
/// shift lies on the edge of the search (the guess was not near a minimum: a wrong match). Both images
/// 8-bit grey (InputError otherwise).
std::optional<Eigen::Vector2d> refine_match(const cv::Mat& from, const Eigen::Vector2d& from_point, const cv::Mat& to,
                                            const Eigen::Vector2d& to_guess, RefineAxes axes,
                                            const SubpixelParams& params = {});

}  // namespace vsnav::vision
