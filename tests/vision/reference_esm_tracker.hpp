#pragma once

// The textbook ESM (Benhimane & Malis, "Real-time image-based tracking of planes using efficient second-order
// minimization", IROS 2004), written plainly as the oracle of the optimised vsnav::vision::EsmTracker: one
// resolution, the current image warped into the reference frame with OpenCV, the 8 parameters of sl(3) with
// H ← H exp(A(x)), the Jacobian from the mean of the template's and the warped image's gradients, and the affine
// illumination a T + b solved with them (Silveira & Malis 2007). No pyramid, no robust weights, no buffers kept
// between frames: slow on purpose and easy to check. Test and benchmark code only.

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "vsnav/vision/esm_tracker.hpp"
#include "vsnav/vision/poster_quad.hpp"

namespace vsnav::testutil {

class ReferenceEsmTracker {
 public:
  /// `reference`: 8-bit grey; `ref_corners`: the poster's corners in it [px]. Of `params` it uses
  /// sampling_step, max_iterations (all of them on its one level), convergence_px, estimate_gain_bias and
  /// min_zncc. Throws InputError for an empty or non-8-bit image or a poster of fewer than 64 samples.
  ReferenceEsmTracker(const cv::Mat& reference, const vision::Quad& ref_corners, const vision::EsmParams& params = {});

  /// Refines `cur_H_ref_guess` on `current` (8-bit grey); lost when ZNCC < min_zncc, fewer than a quarter of the
  /// samples stay inside the image, or the solution is not finite.
  vision::EsmResult track(const cv::Mat& current, const Eigen::Matrix3d& cur_H_ref_guess) const;

 private:
  vision::EsmParams params_;
  vision::Quad ref_corners_;
  cv::Mat template_;   // CV_32F, the reference image
  cv::Mat grad_u_;     // ∂T/∂u [grey/px], central differences
  cv::Mat grad_v_;     // ∂T/∂v
  std::vector<cv::Point> samples_;  // reference pixels inside the poster, every sampling_step
  Eigen::Matrix3d ref_T_norm_ = Eigen::Matrix3d::Identity();  // normalized template coordinates → pixels
  double norm_unit_px_ = 1.0;                                // pixels per normalized unit
};

}  // namespace vsnav::testutil
