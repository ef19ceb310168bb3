// The detector on the thesis's poster rendered by the simulator far away: the random scenarios start the
// robot up to 11 m from the poster, where it is under 30 px wide.

#include <gtest/gtest.h>

#include <utility>

#include "vision/poster_range_scene.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/vision/landmark_detector.hpp"

namespace vsnav::vision {
namespace {

using geometry::deg_to_rad;
using testutil::PosterRangeScene;

// At 11 m the poster is 29 px wide, at 13 m 25 px (and 40° off its normal 0.77 as wide): ESM on its pixels
// puts every corner within a pixel (docs/vision.md's range table: worst 1.02 px), so 1.5 px (5 % of its
// width) is a real bound, where a keypoint-only estimate is off by 2 px. Beyond ~11 m the feature path
// finds nothing at 40° and the far search must.
TEST(LandmarkDetectorRange, FindsThePosterAt11And13MetresWithCornersWithinOneAndAHalfPixels) {
  const PosterRangeScene scene;
  LandmarkDetector detector(scene.reference(), scene.reference_corners());
  for (const double distance : {11.0, 13.0}) {
    for (const double bearing_deg : {0.0, 20.0, 40.0}) {
      for (const std::uint64_t noise_seed : {3U, 4U}) {
        const auto view = scene.view(distance, deg_to_rad(bearing_deg), 0.0, noise_seed);
        ASSERT_TRUE(view.whole);
        const auto found = detector.detect(view.image);
        ASSERT_TRUE(found.has_value()) << distance << " m, " << bearing_deg << "°, noise seed " << noise_seed;
        EXPECT_TRUE(found->refined);
        EXPECT_LT(PosterRangeScene::corner_error(found->corners, view.corners), 1.5)
            << distance << " m, " << bearing_deg << "°, noise seed " << noise_seed;
      }
    }
  }
}

TEST(LandmarkDetectorRange, WithoutTheFarSearchThePosterIsLostAt13Metres40DegreesOff) {
  const PosterRangeScene scene;
  DetectorParams params;
  params.far_search.enabled = false;
  LandmarkDetector features_only(scene.reference(), scene.reference_corners(), params);
  LandmarkDetector with_far_search(scene.reference(), scene.reference_corners());
  const auto view = scene.view(13.0, deg_to_rad(40.0), 0.0, 3);
  EXPECT_FALSE(features_only.detect(view.image).has_value());
  const auto found = with_far_search.detect(view.image);
  ASSERT_TRUE(found.has_value());
  EXPECT_TRUE(found->far_search);
}

TEST(LandmarkDetectorRange, FindsNothingFarAwayWhenThePosterIsOutOfView) {
  const PosterRangeScene scene;
  LandmarkDetector detector(scene.reference(), scene.reference_corners());
  for (const double distance : {6.0, 11.0, 14.0}) {
    // Turned 40° away: the 60° camera sees only the textured wall and floor.
    const auto view = scene.view(distance, 0.0, deg_to_rad(40.0), 5);
    EXPECT_FALSE(detector.detect(view.image).has_value()) << distance << " m";
  }
}

TEST(LandmarkDetectorRange, FindsTheRightPosterNextToAnotherOneFarAway) {
  const PosterRangeScene scene(11, 99);
  LandmarkDetector detector(scene.reference(), scene.reference_corners());
  for (const double distance : {8.0, 11.0}) {
    // Both posters in view (the other one 1.5 m beside it, about 8° off at 11 m).
    const auto both = scene.view(distance, 0.0, 0.0, 6);
    const auto found = detector.detect(both.image);
    ASSERT_TRUE(found.has_value()) << distance << " m";
    EXPECT_LT(PosterRangeScene::corner_error(found->corners, both.corners), 1.5) << distance << " m";
  }
}

TEST(LandmarkDetectorRange, TakesNoOtherPosterForItFarAway) {
  const PosterRangeScene scene(11, 99);
  LandmarkDetector detector(scene.reference(), scene.reference_corners());
  // Turned right until the poster leaves the 60° field of view (it is then 31–37° off the axis) while the
  // other one, 1.5 m to its right, is 22–27° off the axis: in view.
  for (const auto& [distance, turn_deg] : {std::pair{8.0, -35.0}, std::pair{11.0, -33.0}}) {
    const auto other_only = scene.view(distance, 0.0, deg_to_rad(turn_deg), 8);
    ASSERT_FALSE(other_only.whole);
    EXPECT_FALSE(detector.detect(other_only.image).has_value()) << distance << " m";
  }
}

}  // namespace
}  // namespace vsnav::vision
