#include "vsnav/vision/homography_fit.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <vector>

#include "support/random.hpp"
#include "vision/planted_matches.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/homography.hpp"

namespace vsnav::vision {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using testutil::mean_corner_error_px;
using testutil::property_cases;
using testutil::Rng;
using testutil::uniform;

Eigen::Matrix3d random_general_homography(Rng& rng) {
  Eigen::Matrix3d H = Eigen::Matrix3d::Identity();
  H(0, 0) = uniform(rng, 0.6, 1.4);
  H(1, 1) = uniform(rng, 0.6, 1.4);
  H(0, 1) = uniform(rng, -0.2, 0.2);
  H(1, 0) = uniform(rng, -0.2, 0.2);
  H(0, 2) = uniform(rng, -60.0, 60.0);
  H(1, 2) = uniform(rng, -60.0, 60.0);
  H(2, 0) = uniform(rng, -4e-4, 4e-4);
  H(2, 1) = uniform(rng, -4e-4, 4e-4);
  return H;
}

TEST(FitFullHomography, RecoversAPlantedHomographyFromFourExactMatches) {
  Rng rng(1);
  for (int c = 0; c < property_cases(300); ++c) {
    SCOPED_TRACE(c);
    const Eigen::Matrix3d truth = random_general_homography(rng);
    const auto planted = testutil::planted_matches(truth, 4, 0.0, 0.0, rng);
    const auto H = fit_full_homography(planted.matches);
    if (!H) {
      continue;  // a random sample may be nearly collinear; that case has its own test
    }
    EXPECT_LT(mean_corner_error_px(*H, truth), 1e-5);  // exact data: only rounding remains
  }
}

TEST(FitFullHomography, AveragesNoiseOverManyMatches) {
  Rng rng(2);
  const Eigen::Matrix3d truth = random_general_homography(rng);
  const auto planted = testutil::planted_matches(truth, 400, 0.0, 1.0, rng);
  const auto H = fit_full_homography(planted.matches);
  ASSERT_TRUE(H.has_value());
  // σ = 1 px over 400 points spread on the poster: the corners move by a few tenths of a pixel.
  EXPECT_LT(mean_corner_error_px(*H, truth), 0.5);
}

TEST(FitFullHomography, RejectsASampleWithThreeCollinearPoints) {
  const std::vector<PointMatch> matches{{{0, 0}, {10, 10}}, {{100, 0}, {110, 12}}, {{200, 0}, {205, 15}},
                                        {{50, 80}, {60, 95}}};
  EXPECT_FALSE(fit_full_homography(matches).has_value());
}

TEST(FitFullHomography, NeedsFourMatches) {
  const std::vector<PointMatch> matches{{{0, 0}, {1, 1}}, {{10, 0}, {11, 1}}, {{0, 10}, {1, 11}}};
  EXPECT_FALSE(fit_full_homography(matches).has_value());
}

// Matches in level normalized coordinates of a planar motion.
std::vector<PointMatch> normalized_matches(const Eigen::Matrix3d& level_H, int count, Rng& rng) {
  std::vector<PointMatch> matches;
  while (static_cast<int>(matches.size()) < count) {
    const Eigen::Vector2d ref = testutil::random_point(rng, 0.4);
    if (const auto cur = geometry::transfer(level_H, ref)) {
      matches.push_back({ref, *cur});
    }
  }
  return matches;
}

TEST(FitPlanarHomography, RecoversThePlantedPlanarModelFromTwoExactMatches) {
  Rng rng(3);
  for (int c = 0; c < property_cases(500); ++c) {
    SCOPED_TRACE(c);
    const Eigen::Matrix3d truth = testutil::random_planar_level_homography(rng);
    const auto H = fit_planar_homography(normalized_matches(truth, 2, rng));
    ASSERT_TRUE(H.has_value());
    // Both are scaled so that h22 = 1 (truth by construction, the fit by its contract).
    EXPECT_LT((*H - truth).norm(), 1e-8);
    EXPECT_TRUE(geometry::has_planar_form(*H));
  }
}

TEST(FitPlanarHomography, RejectsTwoCopiesOfOneMatch) {
  const PointMatch m{{0.1, 0.2}, {0.15, 0.18}};
  const std::vector<PointMatch> matches{m, m};
  EXPECT_FALSE(fit_planar_homography(matches).has_value());
}

TEST(FitPlanarHomography, NeedsTwoMatches) {
  const std::vector<PointMatch> matches{{{0.1, 0.2}, {0.15, 0.18}}};
  EXPECT_FALSE(fit_planar_homography(matches).has_value());
}

TEST(RefineHomography, ReducesTheTransferErrorOfAPerturbedStart) {
  Rng rng(4);
  for (int c = 0; c < 50; ++c) {
    SCOPED_TRACE(c);
    const Eigen::Matrix3d truth = random_general_homography(rng);
    const auto planted = testutil::planted_matches(truth, 100, 0.0, 0.3, rng);
    Eigen::Matrix3d start = truth;
    start(0, 2) += 3.0;
    start(2, 0) += 5e-5;
    const Eigen::Matrix3d refined = refine_homography(start, planted.matches, HomographyForm::full);
    const auto cost = [&](const Eigen::Matrix3d& H) {
      double sum = 0.0;
      for (const PointMatch& m : planted.matches) {
        sum += transfer_error_squared(H, m);
      }
      return sum;
    };
    // The refinement minimizes the transfer error: it ends at least as low as the algebraic DLT optimum
    // (which minimizes a different error), and σ = 0.3 px over 100 points keeps the corners within 1 px.
    const auto dlt = fit_full_homography(planted.matches);
    ASSERT_TRUE(dlt.has_value());
    EXPECT_LE(cost(refined), cost(*dlt) * (1.0 + 1e-9));
    EXPECT_LT(cost(refined), cost(start));
    EXPECT_LT(mean_corner_error_px(refined, truth), 1.0);
  }
}

TEST(RefineHomography, KeepsThePlanarFormWhenAskedTo) {
  Rng rng(5);
  const Eigen::Matrix3d truth = testutil::random_planar_level_homography(rng);
  std::vector<PointMatch> matches = normalized_matches(truth, 50, rng);
  Eigen::Matrix3d start = truth;
  start(0, 0) += 0.02;
  start(2, 2) -= 0.03;
  const Eigen::Matrix3d refined = refine_homography(start, matches, HomographyForm::planar);
  EXPECT_TRUE(geometry::has_planar_form(refined));
  EXPECT_LT((refined - truth).norm(), 1e-6);  // exact data: the refinement reaches the planted model
}

TEST(RefineHomography, RefusesAPlanarRefinementOfANonPlanarStart) {
  Eigen::Matrix3d start = Eigen::Matrix3d::Identity();
  start(0, 1) = 0.1;
  const std::vector<PointMatch> matches{{{0, 0}, {0, 0}}};
  EXPECT_THAT([&] { refine_homography(start, matches, HomographyForm::planar); },
              ThrowsMessage<InputError>(HasSubstr("planar form")));
}

}  // namespace
}  // namespace vsnav::vision
