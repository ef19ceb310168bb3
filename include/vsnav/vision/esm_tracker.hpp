#pragma once

// ESM template tracking of a planar poster (Benhimane & Malis; THESIS §3).
//
// The template is the poster region of the reference image, sampled on a grid. The warp is the homography
// cur_H_ref; its increment lives on sl(3) in normalized template coordinates, H ← H exp(Σ xᵢAᵢ). The cost is
// the SSD between the warped current image and the template under an affine illumination model,
// Σ (Ĩ(p) − (a T(p) + b))², minimized over (x, a, b) with the ESM Jacobian ½(∇Ĩ + a∇T)·∂w/∂x, which
// converges like Newton's method with first derivatives only. A Gaussian pyramid takes large inter-frame
// motions; samples that leave the current image are masked out; a health check (zero-mean normalized
// cross-correlation, visible fraction) reports a lost track instead of returning a wrong homography.
// Optionally the SSD is replaced by Tukey's biweight (iteratively reweighted least squares, the scale from
// the residuals' median absolute deviation), so that template pixels the homography cannot explain (an
// object in front of the plane, a reflection) stop pulling the estimate. The warp (src/vision/sl3_warp.hpp) and
// the cost (src/vision/esm_ssd_cost.hpp) are apart, as ViSP separates its warps from its SSD-ESM cost.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "vsnav/vision/poster_quad.hpp"

namespace vsnav::vision {

struct EsmParams {
  int pyramid_levels = 3;          //!< [1] Gaussian pyramid levels, 1 (full resolution only) … 6
  int sampling_step = 2;           //!< [px] template grid step in reference pixels (with match_scale, within √2 of
                                   //!< that in the current image's pixels), 1 … 16
  int max_iterations = 30;         //!< [1] ESM iterations per pyramid level, ≥ 1
  double convergence_px = 0.005;   //!< [px] stop a level when no template corner moves more than this, > 0
  bool estimate_gain_bias = true;  //!< estimate the affine illumination change a T + b jointly
  double min_zncc = 0.7;           //!< [1] ZNCC of warped image and template below this → lost, in [−1, 1]
  double min_visible_fraction = 0.25;  //!< [1] fraction of the template inside the image below this → lost, (0, 1]
  bool match_scale = true;  //!< match the template's pyramid level to the poster's scale in the frame: a poster seen
                            //!< at half its reference size is tracked with the half-resolution template
  double robust_cutoff = 0.0;  //!< [σ] Tukey biweight cut-off in robust standard deviations of the residuals (4.685
                               //!< is Tukey's 95 %-efficiency value); 0: plain least squares. 0 or ≥ 1

  /// Throws ConfigError naming the field (`esm.<field>`) and its allowed range.
  void validate() const;
};

enum class TrackStatus {
  tracked,  //!< the homography is valid
  lost,     //!< the poster left the image, is occluded or changed beyond recognition
};

struct EsmResult {
  TrackStatus status = TrackStatus::lost;
  Eigen::Matrix3d cur_H_ref = Eigen::Matrix3d::Identity();  //!< pixel homography reference → current
  double zncc = 0.0;              //!< [1] ZNCC over the visible template samples at full resolution
  double visible_fraction = 0.0;  //!< [1] fraction of the template samples inside the current image
  double gain = 1.0;              //!< [1] a of the illumination model Ĩ ≈ a T + b
  double bias = 0.0;              //!< [grey level] b of the illumination model
  int iterations = 0;             //!< [1] ESM iterations over all levels
  int template_level = 0;         //!< [1] the template pyramid level matched with the full-resolution image
                                  //!< (the poster's scale in the frame picks it, see EsmParams::match_scale)
};

/// How many pyramid levels, 1 … max_levels, keep the poster of `cur_H_ref` at least `min_level_size_px` across
/// (√ of its image's area) on the coarsest of them: level l shows it 2^−l times its full-resolution size, and on a
/// level where it is a blob of a few pixels ESM diverges. Throws InputError unless min_level_size_px > 0 and
/// max_levels ≥ 1.
int pyramid_levels_for_poster(const Eigen::Matrix3d& cur_H_ref, const Quad& ref_corners, double min_level_size_px,
                              int max_levels);

/// State: the template's pyramid and every quantity that depends only on it (sample positions, grey levels,
/// their gradients), computed once; and the working buffers, sized once, so that tracking allocates nothing per
/// frame (only the current image's pyramid, when its size changes).
class EsmTracker {
 public:
  /// `reference`: 8-bit grey reference image; `ref_corners`: the poster's corners in it [px], in order
  /// around the quadrilateral. Throws InputError for an empty or non-8-bit-grey image, corners outside it
  /// or a region too small to track (fewer than 64 grid samples) and ConfigError for invalid params.
  EsmTracker(const cv::Mat& reference, const Quad& ref_corners, const EsmParams& params = {});

  /// Refines `cur_H_ref_guess` (e.g. the previous frame's homography, or a detection) on `current`
  /// (8-bit grey, InputError otherwise). Never throws for a bad track: a lost one is a status. The guess, and
  /// the refined homography, follow the convention of a normalized homography (h33 = 1): every poster corner
  /// maps with a positive homogeneous coordinate. One with h33 ≤ 0, or putting a corner on or behind the line
  /// at infinity, is reported lost (without iterating, for the guess).
  EsmResult track(const cv::Mat& current, const Eigen::Matrix3d& cur_H_ref_guess);
  /// The same on at most `image_levels` levels of the image pyramid (clamped to 1 … params.pyramid_levels):
  /// the caller leaves out the coarse levels on which the poster would be too small to lock on to
  /// (pyramid_levels_for_poster).
  EsmResult track(const cv::Mat& current, const Eigen::Matrix3d& cur_H_ref_guess, int image_levels);

  const Quad& reference_corners() const { return ref_corners_; }
  const EsmParams& params() const { return params_; }

 private:
  // One pyramid level of the template: its samples (grid points inside the poster, away from its edge), in
  // grid order, each with its normalized template coordinate, grey level and gradient.
  struct Level {
    double scale = 1.0;      // level pixels per full-resolution pixel, 2^−l
    Eigen::ArrayXf u;        // normalized template coordinate of each sample
    Eigen::ArrayXf v;        // …
    Eigen::ArrayXf value;    // T
    Eigen::ArrayXf grad_u;   // ∂T/∂u (normalized coordinates)
    Eigen::ArrayXf grad_v;   // ∂T/∂v
    std::size_t size() const { return static_cast<std::size_t>(value.size()); }
  };

  // What ESM estimates: the homography (normalized template coordinates → full-resolution pixels) and the
  // illumination a T + b.
  struct EsmState {
    Eigen::Matrix3d cur_H_norm = Eigen::Matrix3d::Identity();
    double gain = 1.0;
    double bias = 0.0;
  };

  struct LevelRefinement {
    EsmState state;
    int iterations = 0;
    bool finite = true;  // false: lost (the poster left the image, or the problem degenerated)
  };

  struct Statistics {
    int visible = 0;
    double mean_warped = 0.0, std_warped = 0.0, mean_template = 0.0, std_template = 0.0, zncc = 0.0;
  };

  // ESM iterations of one pass: the samples of the template level `level` on the image level `image` (image_scale:
  // its pixels per full-resolution pixel).
  LevelRefinement refine_on_level(const Level& level, const cv::Mat& image, double image_scale,
                                  const EsmState& start);
  // The warp of every sample of `level` (x_, y_, inv_z_) and the image's grey level and gradient there
  // (value_, image_dx_, image_dy_; mask_ 0 where masked).
  void sample_current(const Level& level, const cv::Mat& image, const Eigen::Matrix3d& level_H_norm);
  // Ĩ at every sample of `level` (NaN outside the image), into warped_: the health check's bilinear values.
  void warp_values(const Level& level, const cv::Mat& image, const Eigen::Matrix3d& level_H_norm);
  Statistics statistics(const Level& level, const cv::Mat& image, double image_scale, const Eigen::Matrix3d& cur_H_norm);

  EsmParams params_;
  Quad ref_corners_;
  Eigen::Matrix3d norm_from_ref_ = Eigen::Matrix3d::Identity();  // reference pixels → normalized coordinates
  Eigen::Matrix3d ref_from_norm_ = Eigen::Matrix3d::Identity();
  double norm_unit_px_ = 1.0;  // full-resolution pixels per normalized unit
  std::vector<Level> levels_;

  // Working buffers, sized for the finest level, per sample.
  Eigen::ArrayXf x_, y_, inv_z_;                 // the warped sample [level px] and 1/z of its homogeneous point
  Eigen::ArrayXf value_, image_dx_, image_dy_;  // Ĩ and its gradient [grey level / level px] there
  Eigen::ArrayXf mask_;                          // 1: inside the current image, 0: masked
  Eigen::ArrayXf gx_, gy_;                       // ESM gradient in normalized template coordinates
  Eigen::Matrix<float, Eigen::Dynamic, 10, Eigen::ColMajor> jacobian_;  // ESM Jacobian rows, 0 when masked
  Eigen::VectorXf residual_;
  std::vector<float> abs_residuals_;  // |r| of the valid samples, for the robust scale (median)
  std::vector<float> warped_;         // the health check's Ĩ (NaN: outside)
  std::vector<cv::Mat> pyramid_;
};

}  // namespace vsnav::vision
