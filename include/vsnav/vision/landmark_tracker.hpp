#pragma once

// Detection, then tracking (THESIS §3): the detector finds the poster, ESM follows it frame to frame, and
// when ESM reports the track lost the detector runs again on that same frame. ESM can start from the previous
// homography moved on by the last inter-frame motion (predict_motion: a robot turns and drives smoothly, so the
// poster's image moves much as it did one frame earlier), which leaves it fewer iterations; it runs on as many
// pyramid levels as
// keep the poster detector.esm_min_level_size_px across, as the detector's refinement does, so that a far
// poster is not lost on a level where it is a blob of a few pixels.
// The detector is fast enough (a multi-scale ORB model of the reference) to run within one frame period,
// so the robot never has to stop to find its target again (the thesis stops to run SIFT).

#include <Eigen/Core>
#include <optional>

#include "vsnav/vision/esm_tracker.hpp"
#include "vsnav/vision/landmark_detector.hpp"
#include "vsnav/vision/poster_quad.hpp"

namespace vsnav::vision {

struct LandmarkTrackerParams {
  DetectorParams detector;  //!< how the poster is found from scratch (its refine_with_esm and esm are
                            //!< overridden: a redetection is always refined with `esm` below)
  EsmParams esm;            //!< how it is followed, and how a redetection is refined
  bool predict_motion = false;  //!< start ESM from the previous homography moved on by the last inter-frame
                                //!< motion (false: from the previous homography itself); off by default, see
                                //!< docs/vision.md
  /// Near the reference's size, refine each frame's homography once more on every template pixel at full
  /// resolution: esm.sampling_step's sparser grid aliases the poster's fine texture into a bias of about 0.1 px at
  /// the corners (2 cm sideways and 0.45° at a goal 2.65 m from a 0.55 m poster), every pixel into a third of it.
  bool fine_refinement = true;
  double fine_area_ratio = 0.5;  //!< [1] … when the poster covers at least this share of its reference area, > 0

  /// Throws ConfigError naming the field.
  void validate() const;
};

enum class LandmarkStatus {
  tracked,     //!< followed by ESM from the previous frame
  redetected,  //!< found by the detector (first frame, or after a loss) and refined by ESM
  lost,        //!< not in this frame (or not recognizable)
};

/// "tracked", "redetected", "lost".
const char* to_string(LandmarkStatus status);

struct LandmarkObservation {
  LandmarkStatus status = LandmarkStatus::lost;
  Eigen::Matrix3d cur_H_ref = Eigen::Matrix3d::Identity();  //!< valid unless lost
  Quad corners{};         //!< [px] the poster's corners in the frame, valid unless lost
  double zncc = 0.0;      //!< [1] ESM's health measure for this frame
  bool detector_ran = false;  //!< whether this frame needed the detector
  int tracking_iterations = 0;  //!< [1] ESM iterations of the frame-to-frame tracking and the fine refinement (0
                                //!< when neither ran; a redetection's refinement is the detector's)
};

/// State: the detector's reference model, the ESM template, and whether the poster is being tracked.
class LandmarkTracker {
 public:
  /// Throws as LandmarkDetector's and EsmTracker's constructors do.
  LandmarkTracker(const cv::Mat& reference, const Quad& ref_corners, const LandmarkTrackerParams& params = {},
                  const std::optional<PlanarCamera>& camera = std::nullopt);

  /// The poster in the next frame (8-bit grey).
  LandmarkObservation update(const cv::Mat& frame);

  /// Forgets the track: the next update runs the detector.
  void reset() {
    last_cur_H_ref_.reset();
    before_last_cur_H_ref_.reset();
  }
  bool is_tracking() const { return last_cur_H_ref_.has_value(); }

 private:
  // ESM from `guess` on the levels that keep the poster large enough.
  EsmResult track_from(const cv::Mat& frame, const Eigen::Matrix3d& guess);
  // The fine refinement of a found poster (fine_refinement), in place.
  void refine_finely(const cv::Mat& frame, LandmarkObservation& observation);

  LandmarkTrackerParams params_;
  LandmarkDetector detector_;
  EsmTracker esm_;
  EsmTracker fine_esm_;     // every template pixel, full resolution only
  double reference_area_;  // [px²] the poster's in the reference
  std::optional<Eigen::Matrix3d> last_cur_H_ref_;         // the poster in the previous frame
  std::optional<Eigen::Matrix3d> before_last_cur_H_ref_;  // ... and in the frame before it, when both were found
};

}  // namespace vsnav::vision
