#include "vsnav/vision/stereo_motion.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "support/allocation_counter.hpp"
#include "support/random.hpp"
#include "vision/stereo_scene.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::vision {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using testutil::Rng;

struct Errors {
  double rotation_deg;
  double translation_m;
};

Errors motion_errors(const Eigen::Isometry3d& truth, const Eigen::Isometry3d& estimate) {
  return {geometry::rad_to_deg(testutil::rotation_error(truth, estimate)),
          (truth.translation() - estimate.translation()).norm()};
}

TEST(EstimateStereoMotion, IsExactOnNoiseFreeCorrespondences) {
  const StereoRig rig = testutil::simulator_stereo_rig();
  Rng rng(1);
  StereoMotionScratch scratch;
  for (int trial = 0; trial < 20; ++trial) {
    SCOPED_TRACE(trial);
    const Eigen::Isometry3d truth = testutil::random_camera_motion(rng, geometry::deg_to_rad(20.0), 0.0, 0.5);
    const auto scene = testutil::planted_stereo_scene(rig, truth, 100, 0.0, 0.0, rng);
    const auto motion = estimate_stereo_motion(scene.correspondences, rig, {}, rng, scratch);
    ASSERT_TRUE(motion.has_value());
    const Errors e = motion_errors(truth, motion->prev_T_cur);
    EXPECT_LT(e.rotation_deg, 1e-6);
    EXPECT_LT(e.translation_m, 1e-8);
    EXPECT_EQ(motion->inliers, 100);
    EXPECT_LT(motion->rms_px, 1e-6);
  }
}

struct Regime {
  double max_rotation_deg;
  double min_translation_m;
  double max_translation_m;
};

struct RegimeErrors {
  std::vector<double> rotation_deg;
  std::vector<double> translation_m;
  std::vector<double> relative_translation;  // over the true |t|
  int fewest_inliers_found = 1 << 30;        // as a percentage of the true inliers
  int most_outliers_accepted = 0;
};

double median(std::vector<double> values) {
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

double worst(const std::vector<double>& values) { return *std::max_element(values.begin(), values.end()); }

// 300 circle matches of a room 1–8 m deep seen by the simulator's rig, σ = 0.5 px on every pixel coordinate,
// 30 % wrong temporal matches, random motions of the regime.
RegimeErrors errors_over_random_scenes(const Regime& regime, std::uint64_t seed) {
  const StereoRig rig = testutil::simulator_stereo_rig();
  Rng rng(seed);
  StereoMotionScratch scratch;
  RegimeErrors errors;
  for (int trial = 0; trial < testutil::property_cases(100); ++trial) {
    const Eigen::Isometry3d truth = testutil::random_camera_motion(
        rng, geometry::deg_to_rad(regime.max_rotation_deg), regime.min_translation_m, regime.max_translation_m);
    const auto scene = testutil::planted_stereo_scene(rig, truth, 300, 0.3, 0.5, rng);
    const auto motion = estimate_stereo_motion(scene.correspondences, rig, {}, rng, scratch);
    if (!motion) {
      ADD_FAILURE() << "no estimate in trial " << trial;
      continue;
    }
    const Errors e = motion_errors(truth, motion->prev_T_cur);
    errors.rotation_deg.push_back(e.rotation_deg);
    errors.translation_m.push_back(e.translation_m);
    errors.relative_translation.push_back(e.translation_m / truth.translation().norm());
    const int true_inliers = static_cast<int>(std::count(scene.outlier.begin(), scene.outlier.end(), false));
    errors.fewest_inliers_found = std::min(errors.fewest_inliers_found, 100 * motion->inliers / true_inliers);
    errors.most_outliers_accepted = std::max(errors.most_outliers_accepted, motion->inliers - true_inliers);
  }
  return errors;
}

// What the robot's camera does between two frames at 15 Hz, and more: up to 5° and 5 cm.
TEST(EstimateStereoMotion, RecoversFrameToFrameMotionsDespiteNoiseAndThirtyPercentOutliers) {
  const RegimeErrors errors = errors_over_random_scenes({5.0, 0.0, 0.05}, 7);
  std::printf("frame-to-frame: rotation error median %.4f° worst %.4f°, translation error median %.2f mm worst %.2f mm\n",
              median(errors.rotation_deg), worst(errors.rotation_deg), 1000.0 * median(errors.translation_m),
              1000.0 * worst(errors.translation_m));
  // Measured over 100 scenes: worst 0.034° and 1.6 mm (1.4 % of the 0.12 m baseline).
  EXPECT_LT(worst(errors.rotation_deg), 0.1);
  EXPECT_LT(worst(errors.translation_m), 0.025 * testutil::simulator_stereo_rig().baseline());
  EXPECT_GE(errors.fewest_inliers_found, 80) << "[%] of the true inliers";
  EXPECT_LE(errors.most_outliers_accepted, 3);
}

// Motions of one to four baselines, as between a keyframe and a later pair. A triangulated point's depth error
// grows as Z², and its image error after the motion with the motion: the error of the translation hardly
// depends on its length, so it is stated relative to it.
TEST(EstimateStereoMotion, RecoversMotionsOfSeveralBaselinesToAboutOnePercent) {
  const double b = testutil::simulator_stereo_rig().baseline();
  const RegimeErrors errors = errors_over_random_scenes({10.0, b, 4.0 * b}, 11);
  std::printf("1-4 baselines: rotation error median %.4f° worst %.4f°, relative translation error median %.4f worst "
              "%.4f\n",
              median(errors.rotation_deg), worst(errors.rotation_deg), median(errors.relative_translation),
              worst(errors.relative_translation));
  // Measured over 100 scenes: medians 0.034° and 0.72 %, worst 0.16° and 2.5 % (the scenes whose near points,
  // the informative ones, moved most: their reprojection carries their depth error times the motion).
  EXPECT_LT(median(errors.rotation_deg), 0.1);
  EXPECT_LT(median(errors.relative_translation), 0.01);
  EXPECT_LT(worst(errors.relative_translation), 0.05);
}

TEST(EstimateStereoMotion, ReturnsNothingWithFewerCorrespondencesThanMinInliers) {
  const StereoRig rig = testutil::simulator_stereo_rig();
  Rng rng(2);
  StereoMotionScratch scratch;
  const StereoRansacParams params;
  const auto scene =
      testutil::planted_stereo_scene(rig, Eigen::Isometry3d::Identity(), params.min_inliers - 1, 0.0, 0.0, rng);
  EXPECT_FALSE(estimate_stereo_motion(scene.correspondences, rig, params, rng, scratch).has_value());
  EXPECT_FALSE(estimate_stereo_motion({}, rig, params, rng, scratch).has_value());
}

TEST(EstimateStereoMotion, ReturnsNothingWhenNoMatchIsRight) {
  const StereoRig rig = testutil::simulator_stereo_rig();
  Rng rng(4);
  StereoMotionScratch scratch;
  const auto scene = testutil::planted_stereo_scene(rig, Eigen::Isometry3d::Identity(), 200, 1.0, 0.5, rng);
  EXPECT_FALSE(estimate_stereo_motion(scene.correspondences, rig, {}, rng, scratch).has_value());
}

TEST(EstimateStereoMotion, ReturnsNothingForPointsOnOneLine) {
  // Points on one 3-D line leave the rotation about it free: every sample is degenerate.
  const StereoRig rig = testutil::simulator_stereo_rig();
  const Eigen::Isometry3d truth(Eigen::Translation3d(0.05, 0.0, 0.2));
  std::vector<StereoCorrespondence> correspondences;
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d prev_point(-1.0 + 0.04 * i, 0.3, 3.0 + 0.02 * i);
    const Eigen::Vector3d cur_point = truth.inverse() * prev_point;
    correspondences.push_back({*rig.project_left(prev_point), *rig.project_right(prev_point),
                               *rig.project_left(cur_point), *rig.project_right(cur_point)});
  }
  Rng rng(5);
  StereoMotionScratch scratch;
  EXPECT_FALSE(estimate_stereo_motion(correspondences, rig, {}, rng, scratch).has_value());
}

TEST(EstimateStereoMotion, IsDeterministicForASeed) {
  const StereoRig rig = testutil::simulator_stereo_rig();
  Rng scene_rng(6);
  const auto scene = testutil::planted_stereo_scene(
      rig, testutil::random_camera_motion(scene_rng, 0.1, 0.1, 0.3), 200, 0.3, 0.5, scene_rng);
  StereoMotionScratch scratch;
  Rng a(42);
  Rng b(42);
  const auto first = estimate_stereo_motion(scene.correspondences, rig, {}, a, scratch);
  const auto second = estimate_stereo_motion(scene.correspondences, rig, {}, b, scratch);
  ASSERT_TRUE(first && second);
  EXPECT_EQ(first->inliers, second->inliers);
  EXPECT_TRUE(first->prev_T_cur.isApprox(second->prev_T_cur, 0.0));
}

TEST(EstimateStereoMotion, AllocatesNothingOnceItsBuffersHaveGrown) {
  const StereoRig rig = testutil::simulator_stereo_rig();
  Rng rng(8);
  const auto scene = testutil::planted_stereo_scene(rig, testutil::random_camera_motion(rng, 0.1, 0.1, 0.3), 300,
                                                    0.3, 0.5, rng);
  StereoMotionScratch scratch;
  ASSERT_TRUE(estimate_stereo_motion(scene.correspondences, rig, {}, rng, scratch).has_value());
  const long before = testutil::allocation_count();
  const auto motion = estimate_stereo_motion(scene.correspondences, rig, {}, rng, scratch);
  const long allocations = testutil::allocation_count() - before;
  ASSERT_TRUE(motion.has_value());
  EXPECT_EQ(allocations, 0);
}

TEST(StereoRansacParams, NamesTheFieldThatIsOutOfRange) {
  const auto rejects = [](auto change, const char* field) {
    StereoRansacParams params;
    change(params);
    EXPECT_THAT([&] { params.validate(); }, ThrowsMessage<ConfigError>(HasSubstr(field)));
  };
  rejects([](StereoRansacParams& p) { p.inlier_threshold_px = 0.0; }, "stereo_odometry.ransac.inlier_threshold_px");
  rejects([](StereoRansacParams& p) { p.confidence = 1.0; }, "stereo_odometry.ransac.confidence");
  rejects([](StereoRansacParams& p) { p.max_iterations = 0; }, "stereo_odometry.ransac.max_iterations");
  rejects([](StereoRansacParams& p) { p.gauss_newton_iterations = 0; },
          "stereo_odometry.ransac.gauss_newton_iterations");
  rejects([](StereoRansacParams& p) { p.min_inliers = 2; }, "stereo_odometry.ransac.min_inliers");
  EXPECT_NO_THROW(StereoRansacParams{}.validate());
}

}  // namespace
}  // namespace vsnav::vision
