#include "vsnav/vision/landmark_tracker.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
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
