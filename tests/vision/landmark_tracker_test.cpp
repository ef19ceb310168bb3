#include "vsnav/vision/landmark_tracker.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <vector>

#include "vision/landmark_test_scene.hpp"

namespace vsnav::vision {
namespace {

using testutil::LandmarkScene;

TEST(LandmarkTracker, DetectsThenTracksThenRedetectsAfterTheLossInTheSameFrame) {
  const LandmarkScene scene;
  LandmarkTracker tracker(scene.reference, scene.ref_corners);
  // The robot turns away (the poster slides out to the right), then back.
  const std::vector<double> shifts{0, 10, 20, 30, 650, 650, 40, 30};
  std::vector<LandmarkStatus> statuses;
  std::vector<bool> detector_ran;
  for (std::size_t k = 0; k < shifts.size(); ++k) {
    const Eigen::Matrix3d truth = LandmarkScene::view_change(0.8, 0.05, 1e-4, 0.0, shifts[k], 0.0);
    const LandmarkObservation seen = tracker.update(scene.view(truth, 1.0, 100 + k));
    statuses.push_back(seen.status);
    detector_ran.push_back(seen.detector_ran);
    if (seen.status != LandmarkStatus::lost) {
      EXPECT_LT(scene.corner_error(seen.cur_H_ref, truth), 0.3) << "frame " << k;  // ESM-refined
    }
  }
  const std::vector<LandmarkStatus> expected{LandmarkStatus::redetected, LandmarkStatus::tracked,
                                             LandmarkStatus::tracked,    LandmarkStatus::tracked,
                                             LandmarkStatus::lost,       LandmarkStatus::lost,
                                             LandmarkStatus::redetected, LandmarkStatus::tracked};
  EXPECT_EQ(statuses, expected);
  EXPECT_EQ(detector_ran, (std::vector<bool>{true, false, false, false, true, true, true, false}));
}

// A 10 s approach filmed at 30 fps (frames 0 … 300): the poster grows from 0.45 to 1.0 of its reference size
// while the view's rotation, perspective and offset vanish; `weave` [px] adds the sideways sway of a robot that
// corrects its heading (one period over the 10 s). The tracker is given only every 30th frame, one per second.
Eigen::Matrix3d approach_view(int frame, double weave) {
  const double t = frame / 300.0;
  return LandmarkScene::view_change(0.45 + 0.55 * t, 0.12 * (1 - t), 2e-4 * (1 - t), 0.0,
                                    weave * std::sin(2.0 * 3.14159265358979 * t) - 60.0 * (1 - t), 20.0 * (1 - t));
}

// Every 30th frame, noise σ = 2 grey levels. Returns how many frames after the first needed the detector.
int track_every_thirtieth_frame(const LandmarkScene& scene, double weave) {
  LandmarkTracker tracker(scene.reference, scene.ref_corners);
  int detector_reruns = 0;
  for (int frame = 0; frame <= 300; frame += 30) {
    SCOPED_TRACE(frame);
    const Eigen::Matrix3d truth = approach_view(frame, weave);
    const LandmarkObservation seen = tracker.update(scene.view(truth, 2.0, 200 + static_cast<std::uint64_t>(frame)));
    EXPECT_NE(seen.status, LandmarkStatus::lost);
    // Measured: at most 0.05 px (worst corner of all frames). The bound is the ESM accuracy target
    // (p95 ≤ 0.1 px at σ = 2), held here by every corner of every frame, since each frame ends with ESM.
    EXPECT_LT(scene.corner_error(seen.cur_H_ref, truth), 0.1);
    detector_reruns += (frame > 0 && seen.detector_ran) ? 1 : 0;
  }
  return detector_reruns;
}

// The "no lost frame when tracking only every 30th frame", on two sequences. On the straight approach
// the corners move up to 19 px between the frames the tracker sees: ESM's pyramid alone keeps the track (the
// detector never runs again). With an 80 px sway they move up to 64 px, beyond ESM's basin (about 25 px, see
// esm_tracker_test): ESM then reports the track lost on several frames (6 of 10, measured), and what keeps
// the tracker from reporting a lost frame is its re-detection in that same frame.
TEST(LandmarkTracker, LosesNoFrameOfAnApproachSeenOnlyEveryThirtiethFrame) {
  const LandmarkScene scene;
  EXPECT_EQ(track_every_thirtieth_frame(scene, 0.0), 0);  // ESM alone
}

TEST(LandmarkTracker, LosesNoFrameOfASwayingApproachSeenOnlyEveryThirtiethFrameByRedetecting) {
  const LandmarkScene scene;
  EXPECT_GT(track_every_thirtieth_frame(scene, 80.0), 0);  // ESM lost some frames; the detector found them again
}

// A robot turning steadily: the poster slides 12 px and turns 0.3° per frame, at σ = 2 grey levels. Started from
// the last frame's motion continued, ESM has less to correct than from the last frame's homography: fewer
// iterations (measured: 274 against 304 over the 19 tracked frames: each of the 3 pyramid levels still iterates
// until its own convergence test passes), the same accuracy.
int track_a_steady_turn(const LandmarkScene& scene, bool predict_motion) {
  LandmarkTrackerParams params;
  params.predict_motion = predict_motion;
  LandmarkTracker tracker(scene.reference, scene.ref_corners, params);
  int iterations = 0;
  for (int frame = 0; frame < 20; ++frame) {
    SCOPED_TRACE(frame);
    const Eigen::Matrix3d truth = LandmarkScene::view_change(0.7, 0.005 * frame, 5e-5, 0.0, -110.0 + 12.0 * frame, 10.0);
    const LandmarkObservation seen = tracker.update(scene.view(truth, 2.0, 300 + static_cast<std::uint64_t>(frame)));
    EXPECT_EQ(seen.status, frame == 0 ? LandmarkStatus::redetected : LandmarkStatus::tracked);
    EXPECT_LT(scene.corner_error(seen.cur_H_ref, truth), 0.1);
    iterations += seen.tracking_iterations;
  }
  return iterations;
}

TEST(LandmarkTracker, StartsEsmFromTheLastMotionContinuedAndNeedsFewerIterations) {
  const LandmarkScene scene;
  const int predicted = track_a_steady_turn(scene, true);
  const int from_last = track_a_steady_turn(scene, false);
  EXPECT_LT(predicted, 0.95 * from_last) << predicted << " vs " << from_last;
}

TEST(LandmarkTracker, ResetMakesTheNextFrameRunTheDetector) {
  const LandmarkScene scene;
  LandmarkTracker tracker(scene.reference, scene.ref_corners);
  const cv::Mat frame = scene.view(LandmarkScene::view_change(0.9, 0.0, 0.0, 0.0, 0.0, 0.0));
  EXPECT_EQ(tracker.update(frame).status, LandmarkStatus::redetected);
  EXPECT_TRUE(tracker.is_tracking());
  tracker.reset();
  EXPECT_FALSE(tracker.is_tracking());
  const LandmarkObservation again = tracker.update(frame);
  EXPECT_TRUE(again.detector_ran);
  EXPECT_EQ(again.status, LandmarkStatus::redetected);
}

TEST(LandmarkStatus, HasTheNamesOfTheTrackCsv) {
  EXPECT_STREQ(to_string(LandmarkStatus::tracked), "tracked");
  EXPECT_STREQ(to_string(LandmarkStatus::redetected), "redetected");
  EXPECT_STREQ(to_string(LandmarkStatus::lost), "lost");
}

}  // namespace
}  // namespace vsnav::vision
