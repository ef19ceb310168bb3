#include "vsnav/vision/landmark_tracker.hpp"

namespace vsnav::vision {
namespace {

// A redetection is refined and checked by ESM with the tracker's own ESM settings, inside the detector.
DetectorParams refining_detector(const LandmarkTrackerParams& params) {
  DetectorParams detector = params.detector;
  detector.refine_with_esm = true;
  detector.esm = params.esm;
  return detector;
}

}  // namespace

void LandmarkTrackerParams::validate() const {
  detector.validate();
  esm.validate();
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
    : detector_(reference, ref_corners, refining_detector(params), camera), esm_(reference, ref_corners, params.esm) {}

LandmarkObservation LandmarkTracker::update(const cv::Mat& frame) {
  LandmarkObservation observation;
  if (last_cur_H_ref_) {
    const EsmResult tracked = esm_.track(frame, *last_cur_H_ref_);
    observation.zncc = tracked.zncc;
    if (tracked.status == TrackStatus::tracked) {
      observation.status = LandmarkStatus::tracked;
      observation.cur_H_ref = tracked.cur_H_ref;
      observation.corners = *map_quad(tracked.cur_H_ref, esm_.reference_corners());
      last_cur_H_ref_ = tracked.cur_H_ref;
      return observation;
    }
    last_cur_H_ref_.reset();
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
  last_cur_H_ref_ = detection->cur_H_ref;
  return observation;
}

}  // namespace vsnav::vision
