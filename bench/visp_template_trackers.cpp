#include "visp_template_trackers.hpp"

#include <cmath>
#include <cstring>
#include <unsupported/Eigen/MatrixFunctions>
#include <visp3/core/vpException.h>
#include <visp3/core/vpImage.h>
#include <visp3/tt/vpTemplateTrackerSSDESM.h>
#include <visp3/tt/vpTemplateTrackerSSDInverseCompositional.h>
#include <visp3/tt/vpTemplateTrackerWarpHomographySL3.h>

namespace vsnav::bench {
namespace {

vpImage<unsigned char> to_visp(const cv::Mat& grey) {
  vpImage<unsigned char> image(static_cast<unsigned int>(grey.rows), static_cast<unsigned int>(grey.cols));
  for (int r = 0; r < grey.rows; ++r) {
    std::memcpy(image[static_cast<unsigned int>(r)], grey.ptr<unsigned char>(r), static_cast<std::size_t>(grey.cols));
  }
  return image;
}

// ViSP's SL3 parameters of a pixel homography: the coordinates of log(H / det(H)^⅓) on its generators
// (vpTemplateTrackerWarpHomographySL3::computeCoeff).
vpColVector sl3_parameters(const Eigen::Matrix3d& cur_H_ref) {
  const Eigen::Matrix3d A = Eigen::Matrix3d(cur_H_ref / std::cbrt(cur_H_ref.determinant())).log();
  vpColVector p(8);
  p[0] = A(0, 2);
  p[1] = A(1, 2);
  p[2] = A(0, 1);
  p[3] = A(1, 0);
  p[4] = A(0, 0);
  p[5] = A(2, 2);
  p[6] = A(2, 0);
  p[7] = A(2, 1);
  return p;
}

std::unique_ptr<vpTemplateTracker> make_tracker(VispMethod method, vpTemplateTrackerWarp* warp) {
  if (method == VispMethod::ssd_esm) {
    return std::make_unique<vpTemplateTrackerSSDESM>(warp);
  }
  return std::make_unique<vpTemplateTrackerSSDInverseCompositional>(warp);
}

}  // namespace

struct VispTemplateTracker::State {
  vpTemplateTrackerWarpHomographySL3 warp;
  std::unique_ptr<vpTemplateTracker> tracker;
  std::vector<vpImage<unsigned char>> frames;
};

VispTemplateTracker::VispTemplateTracker(VispMethod method, const cv::Mat& reference,
                                         const std::array<Eigen::Vector2d, 4>& ref_corners,
                                         const std::vector<cv::Mat>& frames)
    : state_(std::make_unique<State>()) {
  state_->tracker = make_tracker(method, &state_->warp);
  vpTemplateTracker& tracker = *state_->tracker;
  tracker.setSampling(2, 2);
  tracker.setLambda(0.001);
  tracker.setIterationMax(30);
  tracker.setPyramidal(2, 0);
  // The poster as two triangles (ViSP's template zone); vpImagePoint(row, column).
  std::vector<vpImagePoint> zone;
  for (const std::size_t c : {0, 1, 2, 0, 2, 3}) {
    zone.emplace_back(ref_corners[c].y(), ref_corners[c].x());
  }
  tracker.initFromPoints(to_visp(reference), zone, false);
  for (const cv::Mat& f : frames) {
    state_->frames.push_back(to_visp(f));
  }
}

VispTemplateTracker::~VispTemplateTracker() = default;

Eigen::Matrix3d VispTemplateTracker::track(std::size_t index, const Eigen::Matrix3d& cur_H_ref_guess) {
  vpTemplateTracker& tracker = *state_->tracker;
  tracker.setp(sl3_parameters(cur_H_ref_guess));
  try {
    tracker.track(state_->frames.at(index));
  } catch (const vpException&) {
    return cur_H_ref_guess;  // diverged: the accuracy counter shows it
  }
  state_->warp.computeCoeff(tracker.getp());
  const vpHomography G = state_->warp.getHomography();
  Eigen::Matrix3d H;
  for (unsigned int r = 0; r < 3; ++r) {
    for (unsigned int c = 0; c < 3; ++c) {
      H(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = G[r][c];
    }
  }
  return H / H(2, 2);
}

}  // namespace vsnav::bench
