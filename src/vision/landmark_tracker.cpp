#include "vsnav/vision/landmark_tracker.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "vsnav/vision/vision_parameters.hpp"

namespace vsnav::vision {
namespace {

// A redetection is refined and checked by ESM with the tracker's own ESM settings, inside the detector.
DetectorParams refining_detector(const LandmarkTrackerParams& params) {
  DetectorParams detector = params.detector;
  detector.refine_with_esm = true;
  detector.esm = params.esm;
  return detector;
}

// [px] the fine refinement converges this far: a view near the goal weighs alone in the goal's estimate, which the
// final approach steers on at 30 rad/s per metre sideways, so where ESM stops must depend little on its guess.
constexpr double kFineConvergencePx = 0.001;

EsmParams fine_esm(const EsmParams& esm) {
  EsmParams fine = esm;
  fine.sampling_step = 1;
  fine.pyramid_levels = 1;  // it starts from a converged homography
  fine.convergence_px = std::min(esm.convergence_px, kFineConvergencePx);
  return fine;
}

}  // namespace

void LandmarkTrackerParams::validate() const {
  landmark_tracker_parameters().validate(*this, "tracker");
}

const char* to_string(LandmarkStatus status) {
  switch (status) {
    case LandmarkStatus::tracked:
      return "tracked";
    case LandmarkStatus::redetected:
      return "redetected";
    case LandmarkStatus::lost:
      return "lost";
  }
  return "unknown";
}

LandmarkTracker::LandmarkTracker(const cv::Mat& reference, const Quad& ref_corners, const LandmarkTrackerParams& params,
                                 const std::optional<PlanarCamera>& camera)
    : params_(params),
      detector_(reference, ref_corners, refining_detector(params), camera),
      esm_(reference, ref_corners, params.esm),
      fine_esm_(reference, ref_corners, fine_esm(params.esm)),
      reference_area_(std::abs(signed_area(ref_corners))) {}

EsmResult LandmarkTracker::track_from(const cv::Mat& frame, const Eigen::Matrix3d& guess) {
  const int levels = pyramid_levels_for_poster(guess, esm_.reference_corners(), params_.detector.esm_min_level_size_px,
                                               params_.esm.pyramid_levels);
  return esm_.track(frame, guess, levels);
}

void LandmarkTracker::refine_finely(const cv::Mat& frame, LandmarkObservation& observation) {
  const double area = std::abs(signed_area(observation.corners));
  if (!params_.fine_refinement || area < params_.fine_area_ratio * reference_area_) {
    return;
  }
  const EsmResult fine = fine_esm_.track(frame, observation.cur_H_ref, 1);
  observation.tracking_iterations += fine.iterations;
  if (fine.status == TrackStatus::tracked) {
    observation.cur_H_ref = fine.cur_H_ref;
    observation.corners = *map_quad(fine.cur_H_ref, esm_.reference_corners());
    observation.zncc = fine.zncc;
  }
}

LandmarkObservation LandmarkTracker::update(const cv::Mat& frame) {
  LandmarkObservation observation;
  if (last_cur_H_ref_) {
    const Eigen::Matrix3d& last = *last_cur_H_ref_;
    EsmResult tracked;
    if (params_.predict_motion && before_last_cur_H_ref_) {
      // Constant inter-frame motion: the poster moves from the last frame as it moved into it.
      const Eigen::Matrix3d predicted = last * before_last_cur_H_ref_->inverse() * last;
      if (predicted.allFinite() && predicted(2, 2) > 0.0) {
        tracked = track_from(frame, predicted / predicted(2, 2));
        observation.tracking_iterations += tracked.iterations;
      }
    }
    if (tracked.status != TrackStatus::tracked) {
      // No prediction yet, or the motion changed beyond what ESM recovers from it: from the last homography.
      tracked = track_from(frame, last);
      observation.tracking_iterations += tracked.iterations;
    }
    observation.zncc = tracked.zncc;
    if (tracked.status == TrackStatus::tracked) {
      observation.status = LandmarkStatus::tracked;
      observation.cur_H_ref = tracked.cur_H_ref;
      observation.corners = *map_quad(tracked.cur_H_ref, esm_.reference_corners());
      refine_finely(frame, observation);
      before_last_cur_H_ref_ = last_cur_H_ref_;
      last_cur_H_ref_ = observation.cur_H_ref;
      return observation;
    }
    reset();
  }
  // Lost, or never found: detect in this same frame; the detector's ESM refines the detection to sub-pixel
  // accuracy and confirms it with its health check.
  observation.detector_ran = true;
  const auto detection = detector_.detect(frame);
  if (!detection) {
    return observation;
  }
  observation.zncc = detection->zncc;
  observation.status = LandmarkStatus::redetected;
  observation.cur_H_ref = detection->cur_H_ref;
  observation.corners = detection->corners;
  refine_finely(frame, observation);
  before_last_cur_H_ref_.reset();  // a detection starts a new track: no motion measured yet
  last_cur_H_ref_ = observation.cur_H_ref;
  return observation;
}

}  // namespace vsnav::vision
