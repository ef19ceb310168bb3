#include "vsnav/vision/landmark_detector.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include "vision/landmark_test_scene.hpp"
#include "vsnav/error.hpp"

namespace vsnav::vision {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using testutil::LandmarkScene;

TEST(LandmarkDetector, FindsThePosterUnderAChangeOfViewpoint) {
  const LandmarkScene scene;
  LandmarkDetector detector(scene.reference, scene.ref_corners);
  const Eigen::Matrix3d truth = LandmarkScene::view_change(0.7, 0.3, 2e-4, -1e-4, 30.0, -20.0);
  const auto detection = detector.detect(scene.view(truth));
  ASSERT_TRUE(detection.has_value());
  EXPECT_LT(scene.corner_error(detection->cur_H_ref, truth), 2.0);  // features to ~1 px, σ = 1 noise
  EXPECT_GE(detection->inliers, 30);
  EXPECT_LE(detection->inliers, detection->matches);
  const auto mapped = map_quad(truth, scene.ref_corners);
  EXPECT_LT((detection->corners[2] - (*mapped)[2]).norm(), 2.0);
}

TEST(LandmarkDetector, TheMultiScaleModelFindsAPosterSeenFarAway) {
  const LandmarkScene scene;
  // A quarter of its reference size: beyond what ORB's own 8-level, 1.2× pyramid of the frame covers
  // against a single-scale model.
  const Eigen::Matrix3d truth = LandmarkScene::view_change(0.25, 0.1, 0.0, 0.0, -100.0, 50.0);
  const cv::Mat frame = scene.view(truth);
  LandmarkDetector multi_scale(scene.reference, scene.ref_corners);
  const auto found = multi_scale.detect(frame);
  ASSERT_TRUE(found.has_value());
  EXPECT_LT(scene.corner_error(found->cur_H_ref, truth), 3.0);
}

TEST(LandmarkDetector, GivesAFrameTheSameAnswerWhateverWasDetectedBefore) {
  const LandmarkScene scene;
  const cv::Mat frame_a = scene.view(LandmarkScene::view_change(0.4, 0.1, 0.0, 0.0, 0.0, 0.0), 1.0, 11);
  const cv::Mat frame_b = scene.view(LandmarkScene::view_change(0.8, -0.2, 3e-4, 0.0, 20.0, 0.0), 1.0, 12);
  for (const bool refine : {false, true}) {
    DetectorParams params;
    params.refine_with_esm = refine;
    LandmarkDetector detector(scene.reference, scene.ref_corners, params);
    const auto first = detector.detect(frame_a);
    ASSERT_TRUE(detector.detect(frame_b).has_value());
    const auto again = detector.detect(frame_a);
    ASSERT_TRUE(first.has_value());
    ASSERT_TRUE(again.has_value());
    EXPECT_EQ(first->cur_H_ref, again->cur_H_ref) << "refine_with_esm = " << refine;
    EXPECT_EQ(first->inliers, again->inliers);
  }
}

// The frames where keypoints alone left a corner 6 px off: the poster at 0.3 of its reference size, and
// a strong blur (σ = 3 px). ESM's refinement on the poster's pixels brings every corner within a pixel, far
// inside the 5 px that the detection bench counts as found.
TEST(LandmarkDetector, RefinedCornersOfAFarOrBlurredPosterAreWithinAPixel) {
  const LandmarkScene scene;
  LandmarkDetector detector(scene.reference, scene.ref_corners);
  const Eigen::Matrix3d far = LandmarkScene::view_change(0.3, 0.1, 0.0, 0.0, 0.0, 0.0);
  const Eigen::Matrix3d near = LandmarkScene::view_change(0.8, 0.05, 0.0, 0.0, 0.0, 0.0);
  for (const std::uint64_t seed : {3U, 4U, 5U}) {
    const auto far_found = detector.detect(scene.view(far, 1.0, seed));
    ASSERT_TRUE(far_found.has_value()) << "seed " << seed;
    EXPECT_TRUE(far_found->refined);
    EXPECT_GE(far_found->zncc, 0.7);
    EXPECT_LT(scene.corner_error(far_found->cur_H_ref, far), 1.0) << "seed " << seed;
    cv::Mat blurred;
    cv::GaussianBlur(scene.view(near, 1.0, seed), blurred, cv::Size(), 3.0);
    const auto blurred_found = detector.detect(blurred);
    ASSERT_TRUE(blurred_found.has_value()) << "seed " << seed;
    EXPECT_LT(scene.corner_error(blurred_found->cur_H_ref, near), 1.0) << "seed " << seed;
  }
}

TEST(LandmarkDetector, FindsNothingWhereThereIsNoPoster) {
  const LandmarkScene scene;
  LandmarkDetector detector(scene.reference, scene.ref_corners);
  EXPECT_FALSE(detector.detect(procedural_poster(640, 480, 777)).has_value());
}

// Found by the navigator harness: the far search's image pyramid asked cv::resize for a level of no pixels on
// frames a few pixels across (a cv::Exception out of Navigator::step), as the feature extractors did.
TEST(LandmarkDetector, FindsNothingInFramesOfAFewPixelsAndThrowsNothing) {
  const LandmarkScene scene;
  DetectorParams params;
  params.far_search.enabled = true;
  LandmarkDetector detector(scene.reference, scene.ref_corners, params);
  for (const cv::Size size : {cv::Size(1, 1), cv::Size(1, 240), cv::Size(320, 1), cv::Size(2, 2), cv::Size(3, 3),
                              cv::Size(5, 200), cv::Size(15, 15), cv::Size(17, 9), cv::Size(40, 30)}) {
    cv::Mat frame;  // texture without the poster, so that the far search reaches its pyramid and finds nothing
    cv::resize(procedural_poster(640, 480, 777), frame, size, 0.0, 0.0, cv::INTER_AREA);
    EXPECT_FALSE(detector.detect(frame).has_value()) << size;
  }
}

TEST(LandmarkDetector, UsesTheConstrainedModelWhenGivenTheCamera) {
  const LandmarkScene scene;
  DetectorParams params;
  params.ransac.model = HomographyModel::planar_refit;
  Eigen::Matrix3d K;
  K << 500, 0, 319.5, 0, 500, 239.5, 0, 0, 1;
  LandmarkDetector detector(scene.reference, scene.ref_corners, params, PlanarCamera{K, 0.0});
  const Eigen::Matrix3d truth = LandmarkScene::view_change(0.6, 0.0, 3e-4, 0.0, 40.0, 0.0);
  const auto detection = detector.detect(scene.view(truth));
  ASSERT_TRUE(detection.has_value());
  EXPECT_LT(scene.corner_error(detection->cur_H_ref, truth), 2.0);
}

TEST(LandmarkDetector, RejectsAPlanarModelWithoutTheCamera) {
  const LandmarkScene scene;
  DetectorParams params;
  params.ransac.model = HomographyModel::planar;
  EXPECT_THAT([&] { LandmarkDetector(scene.reference, scene.ref_corners, params); },
              ThrowsMessage<InputError>(HasSubstr("needs the camera intrinsics")));
}

TEST(LandmarkDetector, RejectsAnUntexturedReference) {
  const LandmarkScene scene;
  const cv::Mat blank(480, 640, CV_8UC1, cv::Scalar(128));
  EXPECT_THAT([&] { LandmarkDetector(blank, scene.ref_corners); }, ThrowsMessage<InputError>(HasSubstr("has no orb features")));
}

TEST(DetectorParams, RejectsAScaleOutsideTheUnitInterval) {
  DetectorParams params;
  params.reference_scales = {1.0, 1.5};
  EXPECT_THAT([&] { params.validate(); }, ThrowsMessage<ConfigError>(HasSubstr("detector.reference_scales")));
}

}  // namespace
}  // namespace vsnav::vision
