#include "vsnav/navigation/target_sensing.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "navigation_scene.hpp"

namespace {

namespace scene = vsnav::navigation::testscene;
using vsnav::geometry::Pose2;
using vsnav::navigation::TargetSensing;
using vsnav::navigation::TargetSighting;
using vsnav::navigation::TargetState;

constexpr double kTick = 1.0 / 15.0;  // [s] the camera's period

TargetSensing sensing_of(const vsnav::navigation::MissionTarget& target) {
  return TargetSensing(target, vsnav::navigation::TargetMemoryParams{},
                       vsnav::vision::LandmarkTracker(target.reference_image, target.reference_corners, {},
                                                      vsnav::vision::PlanarCamera{target.camera.K(), 0.0}));
}

const cv::Mat& blank_image() {
  static const cv::Mat blank(480, 640, CV_8UC1, cv::Scalar(90));
  return blank;
}

TEST(TargetSensing, ARoutesNextLandmarkExpectedOutOfViewIsNotLookedFor) {
  const Pose2 away{scene::kGoal.x - 1.5, scene::kGoal.y, 3.0};  // the landmark behind the camera
  TargetSensing sensing = sensing_of(scene::textured_target());
  sensing.expect_at(scene::odom_T_cam(scene::kGoal), 0.0);
  // The tick of the switch looks once: nothing located the landmark before it.
  EXPECT_TRUE(sensing.update(0.0, blank_image(), scene::odom_T_cam(away)).detector_ran);
  for (int tick = 1; tick <= 5; ++tick) {
    const TargetSighting sighting = sensing.update(tick * kTick, blank_image(), scene::odom_T_cam(away));
    EXPECT_FALSE(sighting.detector_ran);
    EXPECT_EQ(sighting.estimate.state, TargetState::estimated);
    EXPECT_FALSE(sensing.memory().has_seen());
  }
}

TEST(TargetSensing, ARoutesNextLandmarkExpectedInViewIsLookedForOncePerLookPeriod) {
  const Pose2 facing{scene::kGoal.x - 1.5, scene::kGoal.y, 0.0};  // the landmark straight ahead, not in the image
  TargetSensing sensing = sensing_of(scene::textured_target());
  sensing.expect_at(scene::odom_T_cam(scene::kGoal), 0.2);
  int looks = 0;
  for (int tick = 0; tick < 30; ++tick) {  // 2 s
    looks += sensing.update(tick * kTick, blank_image(), scene::odom_T_cam(facing)).detector_ran ? 1 : 0;
  }
  EXPECT_EQ(looks, 10);  // every third image: 0.2 s at 15 Hz
}

TEST(TargetSensing, ALandmarkNeverSeenNorExpectedIsLookedForInEveryImage) {
  TargetSensing sensing = sensing_of(scene::textured_target());
  for (int tick = 0; tick < 4; ++tick) {
    const TargetSighting sighting =
        sensing.update(tick * kTick, blank_image(), scene::odom_T_cam(Pose2{0.0, 0.0, 3.0 * tick}));
    EXPECT_TRUE(sighting.detector_ran);
    EXPECT_EQ(sighting.estimate.state, TargetState::absent);
  }
}

}  // namespace
