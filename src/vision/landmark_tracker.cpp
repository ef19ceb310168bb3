#include "vsnav/vision/landmark_tracker.hpp"

namespace vsnav::vision {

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
    : detector_(reference, ref_corners, params.detector, camera), esm_(reference, ref_corners, params.esm) {}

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
  // Lost, or never found: detect in this same frame, then let ESM refine the detection to sub-pixel
  // accuracy and confirm it with its health check.
  observation.detector_ran = true;
  const auto detection = detector_.detect(frame);
  if (!detection) {
    return observation;
  }
  const EsmResult refined = esm_.track(frame, detection->cur_H_ref);
  observation.zncc = refined.zncc;
  if (refined.status != TrackStatus::tracked) {
    return observation;
  }
  observation.status = LandmarkStatus::redetected;
  observation.cur_H_ref = refined.cur_H_ref;
  observation.corners = *map_quad(refined.cur_H_ref, esm_.reference_corners());
  last_cur_H_ref_ = refined.cur_H_ref;
  return observation;
}

}  // namespace vsnav::vision
