#pragma once

// ViSP 3.5's template trackers as benchmark baselines of our ESM tracker, behind an interface free of
// ViSP's types: ViSP 3.5's headers are not valid C++20, so they are compiled apart (as C++17) in
// visp_template_trackers.cpp, and only when ViSP is installed (a bench-only dependency).

#include <Eigen/Core>
#include <array>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <vector>

namespace vsnav::bench {

enum class VispMethod {
  ssd_esm,                     //!< vpTemplateTrackerSSDESM
  ssd_inverse_compositional,  //!< vpTemplateTrackerSSDInverseCompositional
};

/// One ViSP tracker with the SL3 homography warp (G = exp(A(p)) in pixels), sampling 2 in rows and
/// columns, a 2-level pyramid down to full resolution, ViSP's default gain (λ = 0.001), iteration cap (30),
/// gradient threshold and Gaussian pre-filter. The frames are converted to ViSP's images once, at construction, outside the timed work.
class VispTemplateTracker {
 public:
  VispTemplateTracker(VispMethod method, const cv::Mat& reference, const std::array<Eigen::Vector2d, 4>& ref_corners,
                      const std::vector<cv::Mat>& frames);
  ~VispTemplateTracker();
  VispTemplateTracker(const VispTemplateTracker&) = delete;
  VispTemplateTracker& operator=(const VispTemplateTracker&) = delete;

  /// cur_H_ref in frame `index`, tracked from `cur_H_ref_guess`; the guess itself when ViSP throws.
  Eigen::Matrix3d track(std::size_t index, const Eigen::Matrix3d& cur_H_ref_guess);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace vsnav::bench
