#pragma once

// The ESM tracker as it was before the speed work of issue #7 (commit 8c8cc51), kept verbatim as the oracle
// of the optimised vsnav::vision::EsmTracker: the tests compare the two on the same frames and the vision
// benchmark measures the speed-up against it on the thesis experiment's frames. Test and benchmark code only.

#include <Eigen/Core>
#include <array>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "vsnav/vision/esm_tracker.hpp"
#include "vsnav/vision/poster_quad.hpp"

namespace vsnav::testutil {

using vision::EsmParams;
using vision::EsmResult;
using vision::Quad;
using vision::TrackStatus;

/// State: the template's pyramid and every quantity that depends only on it (sample grid, grey levels, their
/// gradients), computed once; and the working buffers, sized once, so that tracking allocates nothing per
/// iteration (only the current image's pyramid, per frame, when its size changes).
class PreviousEsmTracker {
 public:
  /// `reference`: 8-bit grey reference image; `ref_corners`: the poster's corners in it [px], in order
  /// around the quadrilateral. Throws InputError for an empty or non-8-bit-grey image, corners outside it
  /// or a region too small to track (fewer than 64 grid samples) and ConfigError for invalid params.
  PreviousEsmTracker(const cv::Mat& reference, const Quad& ref_corners, const EsmParams& params = {});

  /// Refines `cur_H_ref_guess` (e.g. the previous frame's homography, or a detection) on `current`
  /// (8-bit grey, InputError otherwise). Never throws for a bad track: a lost one is a status.
  EsmResult track(const cv::Mat& current, const Eigen::Matrix3d& cur_H_ref_guess);

  const Quad& reference_corners() const { return ref_corners_; }
  const EsmParams& params() const { return params_; }

 private:
  // One pyramid level of the template: a grid of cols × rows samples, stored row-major.
  struct Level {
    int cols = 0;
    int rows = 0;
    double scale = 1.0;               // level pixels per full-resolution pixel, 2^−l
    std::vector<float> u;             // normalized template coordinate of each grid column
    std::vector<float> v;             // … of each grid row
    std::vector<float> value;         // T at every grid sample
    std::vector<int> active;          // samples inside the poster whose four neighbours are too
    std::vector<float> grad_u;        // ∂T/∂u at active samples (normalized coordinates)
    std::vector<float> grad_v;        // ∂T/∂v
    double value_mean = 0.0;          // over active samples
    double value_std = 0.0;
  };

  struct LevelOutcome {
    int iterations = 0;
    bool finite = true;
  };

  LevelOutcome refine_on_level(int level, const cv::Mat& image, Eigen::Matrix3d& cur_H_norm, double& gain,
                               double& bias);
  void warp_grid(const Level& level, const cv::Mat& image, const Eigen::Matrix3d& level_H_norm);
  // Tukey IRLS: scales the rows of J and r by the square root of each sample's weight.
  void reweight(Eigen::Ref<Eigen::Matrix<float, Eigen::Dynamic, 10>> J, Eigen::Ref<Eigen::VectorXf> r);

  EsmParams params_;
  Quad ref_corners_;
  Eigen::Matrix3d norm_from_ref_ = Eigen::Matrix3d::Identity();  // reference pixels → normalized coordinates
  Eigen::Matrix3d ref_from_norm_ = Eigen::Matrix3d::Identity();
  double norm_unit_px_ = 1.0;  // full-resolution pixels per normalized unit
  std::vector<Level> levels_;

  // Working buffers, sized for the finest level.
  std::vector<float> warped_;                                         // Ĩ at every grid sample (NaN: outside)
  Eigen::Matrix<float, Eigen::Dynamic, 10, Eigen::ColMajor> jacobian_;  // ESM Jacobian rows, 0 when masked
  Eigen::VectorXf residual_;
  std::vector<float> abs_residuals_;  // |r| of the valid samples, for the robust scale (median)
  std::vector<cv::Mat> pyramid_;
};

}  // namespace vsnav::testutil
