#include "vsnav/vision/landmark_detector.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>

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

TEST(LandmarkDetector, FindsNothingWhereThereIsNoPoster) {
  const LandmarkScene scene;
  LandmarkDetector detector(scene.reference, scene.ref_corners);
  EXPECT_FALSE(detector.detect(procedural_poster(640, 480, 777)).has_value());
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
