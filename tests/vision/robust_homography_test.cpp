#include "vsnav/vision/robust_homography.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "support/random.hpp"
#include "vision/planted_matches.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::vision {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using testutil::mean_corner_error_px;
using testutil::Rng;

// A model is correct when the poster's corners land within 2 px of the truth (inlier noise σ = 0.5 px).
constexpr double kCorrectCornerErrorPx = 2.0;

struct Trial {
  HomographyModel model;
  double outlier_ratio;
  double true_tilt_deg;     // the cameras' actual pitch
  double assumed_tilt_deg;  // what the estimator is told
};

// Fraction of `trials` random planar scenes (200 matches each) for which the estimate is correct.
double correct_rate(const Trial& trial, int trials, std::uint64_t seed) {
  Rng rng(seed);
  int correct = 0;
  for (int t = 0; t < trials; ++t) {
    const Eigen::Matrix3d truth = testutil::tilted_pixel_homography(testutil::random_planar_level_homography(rng),
                                                                    geometry::deg_to_rad(trial.true_tilt_deg));
    const auto planted = testutil::planted_matches(truth, 200, trial.outlier_ratio, 0.5, rng);
    RansacParams params;
    params.model = trial.model;
    const PlanarCamera camera{testutil::test_camera_K(), geometry::deg_to_rad(trial.assumed_tilt_deg)};
    const auto estimate = estimate_homography(planted.matches, params, camera, rng);
    if (estimate && mean_corner_error_px(estimate->cur_H_ref, truth) < kCorrectCornerErrorPx) {
      ++correct;
    }
  }
  return static_cast<double>(correct) / trials;
}

TEST(RansacIterationsNeeded, MatchesTheClosedForm) {
  // log(0.01)/log(1 − 0.5⁴) = 71.4 → 72; log(0.001)/log(1 − 0.15²) = 303.5 → 304.
  EXPECT_EQ(ransac_iterations_needed(0.5, 4, 0.99, 100000), 72);
  EXPECT_EQ(ransac_iterations_needed(0.15, 2, 0.999, 100000), 304);
  EXPECT_EQ(ransac_iterations_needed(0.0, 2, 0.999, 500), 500);
  EXPECT_EQ(ransac_iterations_needed(1.0, 4, 0.999, 500), 1);
  EXPECT_EQ(ransac_iterations_needed(0.15, 4, 0.999, 500), 500);  // 13 646 needed, capped
}

TEST(EstimateHomography, FullModelFindsThePlantedModelAtHalfOutliers) {
  Rng rng(11);
  for (int t = 0; t < 30; ++t) {
    SCOPED_TRACE(t);
    const Eigen::Matrix3d truth = testutil::tilted_pixel_homography(testutil::random_planar_level_homography(rng), 0.1);
    const auto planted = testutil::planted_matches(truth, 200, 0.5, 0.5, rng);
    const auto estimate = estimate_homography(planted.matches, RansacParams{}, std::nullopt, rng);
    ASSERT_TRUE(estimate.has_value());
    EXPECT_LT(mean_corner_error_px(estimate->cur_H_ref, truth), 1.0);
    int true_inliers_found = 0;
    for (const int i : estimate->inliers) {
      true_inliers_found += planted.is_inlier[static_cast<std::size_t>(i)] ? 1 : 0;
    }
    // σ = 0.5 px against a 3 px threshold: practically every true inlier is kept.
    EXPECT_GE(true_inliers_found, 97);
    // Adaptive k: w ≈ 0.5 gives k ≈ 107 for p = 0.999 (a few more while w is being learned is fine).
    EXPECT_LE(estimate->iterations, ransac_iterations_needed(0.45, 4, 0.999, 100000));
    EXPECT_LT(estimate->rms_px, 1.0);
  }
}

TEST(EstimateHomography, TwoPointModelIsCorrectAt99PercentOfScenesWith85PercentOutliers) {
  EXPECT_GE(correct_rate({HomographyModel::planar, 0.85, 0.0, 0.0}, 200, 21), 0.99);
}

TEST(EstimateHomography, TwoPointModelIsCorrectAt95PercentOfScenesWith90PercentOutliers) {
  EXPECT_GE(correct_rate({HomographyModel::planar, 0.90, 0.0, 0.0}, 100, 22), 0.95);
}

TEST(EstimateHomography, TwoPointModelUsesAKnownTiltThroughTheVirtualLevelCamera) {
  EXPECT_GE(correct_rate({HomographyModel::planar, 0.85, 10.0, 10.0}, 100, 23), 0.99);
}

TEST(EstimateHomography, PlanarRefitSurvivesAnUnknownDegreeOfTilt) {
  EXPECT_GE(correct_rate({HomographyModel::planar_refit, 0.85, 1.0, 0.0}, 100, 24), 0.95);
  EXPECT_GE(correct_rate({HomographyModel::planar_refit, 0.85, -1.0, 0.0}, 100, 25), 0.95);
}

TEST(EstimateHomography, TwoPointIterationsFollowTheAdaptiveBound) {
  Rng rng(26);
  const Eigen::Matrix3d truth = testutil::tilted_pixel_homography(testutil::random_planar_level_homography(rng), 0.0);
  const auto planted = testutil::planted_matches(truth, 200, 0.85, 0.5, rng);
  RansacParams params;
  params.model = HomographyModel::planar;
  const auto estimate = estimate_homography(planted.matches, params, PlanarCamera{testutil::test_camera_K(), 0.0}, rng);
  ASSERT_TRUE(estimate.has_value());
  // w = 0.15 → k = 304 for p = 0.999; a 4-point sampler would need 13 646.
  EXPECT_LE(estimate->iterations, ransac_iterations_needed(0.13, 2, 0.999, 100000));
  EXPECT_GE(estimate->inliers.size(), 28U);
}

TEST(EstimateHomography, IsDeterministicForASeed) {
  Rng scene(27);
  const Eigen::Matrix3d truth = testutil::tilted_pixel_homography(testutil::random_planar_level_homography(scene), 0.0);
  const auto planted = testutil::planted_matches(truth, 200, 0.7, 0.5, scene);
  Rng a(5);
  Rng b(5);
  const auto first = estimate_homography(planted.matches, RansacParams{}, std::nullopt, a);
  const auto second = estimate_homography(planted.matches, RansacParams{}, std::nullopt, b);
  ASSERT_TRUE(first && second);
  EXPECT_EQ(first->inliers, second->inliers);
  EXPECT_EQ(first->iterations, second->iterations);
  EXPECT_TRUE(first->cur_H_ref.isApprox(second->cur_H_ref, 0.0));
}

TEST(EstimateHomography, GivesNothingForTooFewMatches) {
  Rng rng(1);
  const std::vector<PointMatch> three{{{0, 0}, {1, 1}}, {{10, 0}, {11, 1}}, {{0, 10}, {1, 11}}};
  EXPECT_FALSE(estimate_homography(three, RansacParams{}, std::nullopt, rng).has_value());
}

TEST(EstimateHomography, PlanarModelsNeedTheCamera) {
  Rng rng(1);
  RansacParams params;
  params.model = HomographyModel::planar;
  const std::vector<PointMatch> none;
  EXPECT_THAT([&] { estimate_homography(none, params, std::nullopt, rng); },
              ThrowsMessage<InputError>(HasSubstr("needs the camera")));
}

TEST(RansacParams, RejectsOutOfRangeValuesNamingTheKey) {
  RansacParams params;
  params.inlier_threshold_px = 0.0;
  EXPECT_THAT([&] { params.validate(); }, ThrowsMessage<ConfigError>(HasSubstr("ransac.inlier_threshold_px")));
  params = RansacParams{};
  params.confidence = 1.0;
  EXPECT_THAT([&] { params.validate(); }, ThrowsMessage<ConfigError>(HasSubstr("ransac.confidence: must be in (0, 1)")));
  params = RansacParams{};
  params.max_iterations = 0;
  EXPECT_THAT([&] { params.validate(); }, ThrowsMessage<ConfigError>(HasSubstr("ransac.max_iterations")));
}

TEST(HomographyModel, RoundTripsThroughItsName) {
  for (const HomographyModel m : {HomographyModel::full, HomographyModel::planar, HomographyModel::planar_refit}) {
    EXPECT_EQ(homography_model_from_string(to_string(m)), m);
  }
  EXPECT_THAT([] { homography_model_from_string("affine"); },
              ThrowsMessage<InputError>(HasSubstr("expected full, planar or planar-refit")));
}

}  // namespace
}  // namespace vsnav::vision
