#include "vsnav/vision/esm_tracker.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "support/homographies.hpp"
#include "support/random.hpp"
#include "vision/reference_esm_tracker.hpp"
#include "vsnav/vision/synthetic_views.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/homography.hpp"
#include "vsnav/vision/homography_fit.hpp"

namespace vsnav::vision {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using testutil::Rng;
using testutil::translation_homography;
using testutil::uniform;

constexpr int kWidth = 640;
constexpr int kHeight = 480;

// A perspective change about the image centre: scale s, rotation φ [rad], projective terms (p, q) [1/px],
// then a shift.
Eigen::Matrix3d view_change(double s, double phi, double p, double q, double dx, double dy) {
  Eigen::Matrix3d M;
  M << s * std::cos(phi), -s * std::sin(phi), 0.0, s * std::sin(phi), s * std::cos(phi), 0.0, p, q, 1.0;
  const Eigen::Vector2d c(kWidth / 2.0, kHeight / 2.0);
  return translation_homography(c.x() + dx, c.y() + dy) * M * translation_homography(-c.x(), -c.y());
}

class EsmTrackerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    poster_ = procedural_poster(300, 380, 7);
    ref_H_poster_ = translation_homography(170.0, 50.0);
    reference_ = render_view(poster_, ref_H_poster_, kWidth, kHeight, 0.0, 1);
    ref_corners_ = poster_corners_in_view(poster_, ref_H_poster_);
  }

  cv::Mat view(const Eigen::Matrix3d& cur_H_ref, double noise = 0.0, std::uint64_t seed = 2) const {
    return render_view(poster_, cur_H_ref * ref_H_poster_, kWidth, kHeight, noise, seed);
  }

  double corner_error(const Eigen::Matrix3d& estimated, const Eigen::Matrix3d& truth) const {
    double worst = 0.0;
    for (const Eigen::Vector2d& c : ref_corners_) {
      worst = std::max(worst, ((estimated * c.homogeneous()).hnormalized() - (truth * c.homogeneous()).hnormalized()).norm());
    }
    return worst;
  }

  // The homography that moves each reference corner of `truth` by a random offset of up to `radius` px.
  Eigen::Matrix3d perturbed(const Eigen::Matrix3d& truth, double radius, Rng& rng) const {
    std::vector<PointMatch> matches;
    for (const Eigen::Vector2d& c : ref_corners_) {
      const Eigen::Vector2d mapped = (truth * c.homogeneous()).hnormalized();
      matches.push_back({c, mapped + testutil::random_point(rng, radius)});
    }
    const auto H = fit_full_homography(matches);
    EXPECT_TRUE(H.has_value());
    return *H / (*H)(2, 2);
  }

  cv::Mat poster_;
  Eigen::Matrix3d ref_H_poster_;
  cv::Mat reference_;
  std::array<Eigen::Vector2d, 4> ref_corners_;
};

TEST_F(EsmTrackerTest, ConvergesToATenthOfAPixelFromAPerturbedGuess) {
  EsmTracker tracker(reference_, ref_corners_);
  Rng rng(1);
  for (int trial = 0; trial < 10; ++trial) {
    SCOPED_TRACE(trial);
    const Eigen::Matrix3d truth = view_change(uniform(rng, 0.7, 1.1), uniform(rng, -0.15, 0.15), uniform(rng, -3e-4, 3e-4),
                                              uniform(rng, -3e-4, 3e-4), uniform(rng, -20, 20), uniform(rng, -20, 20));
    const cv::Mat current = view(truth);
    const EsmResult result = tracker.track(current, perturbed(truth, 8.0, rng));
    EXPECT_EQ(result.status, TrackStatus::tracked);
    // Noise-free but resampled twice (render, pyramid): interpolation leaves a few hundredths of a pixel.
    EXPECT_LT(corner_error(result.cur_H_ref, truth), 0.1);
    EXPECT_GT(result.zncc, 0.95);
  }
}

TEST_F(EsmTrackerTest, ThePyramidWidensTheConvergenceBasinToTwentyFivePixels) {
  EsmTracker tracker(reference_, ref_corners_);
  Rng rng(2);
  int converged = 0;
  const int trials = 20;
  for (int trial = 0; trial < trials; ++trial) {
    const Eigen::Matrix3d truth = view_change(uniform(rng, 0.8, 1.0), uniform(rng, -0.1, 0.1), 0.0, 0.0, 0.0, 0.0);
    const EsmResult result = tracker.track(view(truth), perturbed(truth, 25.0, rng));
    converged += (result.status == TrackStatus::tracked && corner_error(result.cur_H_ref, truth) < 0.2) ? 1 : 0;
  }
  EXPECT_GE(converged, 19);
}

TEST_F(EsmTrackerTest, TracksANoisyApproachToATenthOfAPixelAtP95) {
  EsmTracker tracker(reference_, ref_corners_);
  std::vector<double> errors;
  Eigen::Matrix3d estimate = view_change(0.5, 0.05, 1e-4, 0.0, -30.0, 10.0);
  for (int frame = 0; frame <= 10; ++frame) {
    const double progress = frame / 10.0;
    const Eigen::Matrix3d truth =
        view_change(0.5 + 0.45 * progress, 0.05 * (1 - progress), 1e-4 * (1 - progress), 0.0, -30.0 * (1 - progress), 10.0);
    const EsmResult result = tracker.track(view(truth, 2.0, static_cast<std::uint64_t>(frame) + 10), estimate);
    ASSERT_EQ(result.status, TrackStatus::tracked) << "frame " << frame;
    estimate = result.cur_H_ref;
    for (const Eigen::Vector2d& c : ref_corners_) {
      errors.push_back(((estimate * c.homogeneous()).hnormalized() - (truth * c.homogeneous()).hnormalized()).norm());
    }
  }
  std::sort(errors.begin(), errors.end());
  const double p95 = errors[static_cast<std::size_t>(0.95 * static_cast<double>(errors.size() - 1))];
  EXPECT_LE(p95, 0.1);  // the target for σ = 2 grey levels
}

// The textbook ESM (tests/vision/reference_esm_tracker: one level, every sample, plain least squares) is the
// oracle: on the same noisy approach, from the same guesses, the optimised tracker stays under the issue's
// 0.1 px and within twice the textbook's worst-frame error: matching the template's scale meets a half-size
// poster with a quarter of the samples (noise-limited error × √4 at most). Iterations are not compared: the
// textbook's are on one level (72 over these 13 frames), ours are counted over every pyramid level (158).
TEST_F(EsmTrackerTest, IsAsAccurateAsTheTextbookEsm) {
  EsmTracker tracker(reference_, ref_corners_);
  const testutil::ReferenceEsmTracker textbook(reference_, ref_corners_);
  double worst = 0.0;
  double worst_textbook = 0.0;
  Eigen::Matrix3d last_truth = view_change(0.45, 0.05, 1e-4, 0.0, -30.0, 10.0);
  for (int frame = 0; frame <= 12; ++frame) {
    const double progress = frame / 12.0;
    const Eigen::Matrix3d truth = view_change(0.45 + 0.6 * progress, 0.05 * (1 - progress), 1e-4 * (1 - progress), 0.0,
                                              -30.0 * (1 - progress), 10.0);
    const cv::Mat current = view(truth, 2.0, static_cast<std::uint64_t>(frame) + 40);
    const EsmResult ours = tracker.track(current, last_truth);
    const EsmResult reference = textbook.track(current, last_truth);
    ASSERT_EQ(ours.status, TrackStatus::tracked) << "frame " << frame;
    ASSERT_EQ(reference.status, TrackStatus::tracked) << "frame " << frame;
    worst = std::max(worst, corner_error(ours.cur_H_ref, truth));
    worst_textbook = std::max(worst_textbook, corner_error(reference.cur_H_ref, truth));
    last_truth = truth;
  }
  EXPECT_LE(worst, 2.0 * worst_textbook);
  EXPECT_LT(worst, 0.1);
}

TEST_F(EsmTrackerTest, APosterSeenAtHalfItsReferenceSizeMeetsTheHalfResolutionTemplate) {
  Rng rng(5);
  const Eigen::Matrix3d half = view_change(0.5, 0.05, 1e-4, 0.0, 5.0, -5.0);
  const Eigen::Matrix3d near_reference = view_change(0.9, 0.05, 1e-4, 0.0, 5.0, -5.0);
  EsmTracker tracker(reference_, ref_corners_);
  const EsmResult at_half = tracker.track(view(half, 2.0), perturbed(half, 3.0, rng));
  EXPECT_EQ(at_half.status, TrackStatus::tracked);
  EXPECT_EQ(at_half.template_level, 1);
  EXPECT_LT(corner_error(at_half.cur_H_ref, half), 0.1);
  const EsmResult near = tracker.track(view(near_reference, 2.0), perturbed(near_reference, 3.0, rng));
  EXPECT_EQ(near.template_level, 0);
  EXPECT_LT(corner_error(near.cur_H_ref, near_reference), 0.1);
  // Without matching, the full-resolution template meets the half-size poster, as before.
  EsmTracker unmatched(reference_, ref_corners_, EsmParams{.match_scale = false});
  const EsmResult full = unmatched.track(view(half, 2.0), perturbed(half, 3.0, rng));
  EXPECT_EQ(full.template_level, 0);
  EXPECT_LT(corner_error(full.cur_H_ref, half), 0.1);
}

TEST_F(EsmTrackerTest, EstimatesGainAndBiasOfAnIlluminationChange) {
  EsmTracker tracker(reference_, ref_corners_);
  Rng rng(3);
  const Eigen::Matrix3d truth = view_change(0.9, 0.05, 1e-4, 0.0, 10.0, -5.0);
  cv::Mat current;
  view(truth).convertTo(current, CV_8U, 0.6, 30.0);  // darker, lower contrast
  const EsmResult result = tracker.track(current, perturbed(truth, 5.0, rng));
  EXPECT_EQ(result.status, TrackStatus::tracked);
  EXPECT_LT(corner_error(result.cur_H_ref, truth), 0.15);
  EXPECT_NEAR(result.gain, 0.6, 0.03);
  EXPECT_NEAR(result.bias, 30.0, 5.0);
}

TEST_F(EsmTrackerTest, KeepsTrackingWhenPartOfThePosterLeavesTheImage) {
  EsmTracker tracker(reference_, ref_corners_);
  Rng rng(4);
  const Eigen::Matrix3d truth = view_change(1.0, 0.0, 0.0, 0.0, 300.0, 0.0);  // 43 % of the poster beyond the right edge
  const EsmResult result = tracker.track(view(truth), perturbed(truth, 4.0, rng));
  EXPECT_EQ(result.status, TrackStatus::tracked);
  EXPECT_LT(corner_error(result.cur_H_ref, truth), 0.2);
  EXPECT_GT(result.visible_fraction, 0.4);
  EXPECT_LT(result.visible_fraction, 0.7);
}

// A homography and its negative are the same map of the image, but the tracker's guesses and results follow
// the convention of a normalized homography (h33 = 1, every poster corner with a positive homogeneous
// coordinate). A guess breaking it (a sign flipped by some computation, or a reference origin behind the
// camera, whose normalization would put the poster there) is reported lost at once.
TEST_F(EsmTrackerTest, ReportsAGuessWithANegativeH33AsLostWithoutIterating) {
  EsmTracker tracker(reference_, ref_corners_);
  const Eigen::Matrix3d truth = view_change(0.9, 0.05, 1e-4, 0.0, 5.0, -3.0);
  const cv::Mat current = view(truth, 1.0);
  ASSERT_EQ(tracker.track(current, truth).status, TrackStatus::tracked);  // the control

  const EsmResult negated = tracker.track(current, -truth);
  EXPECT_EQ(negated.status, TrackStatus::lost);
  EXPECT_EQ(negated.iterations, 0);

  // Projective term 0.004 /px: the reference origin maps behind the camera (h33 = −0.28) while every poster
  // corner (x ≥ 170 px) maps in front.
  const Eigen::Matrix3d origin_behind = view_change(1.0, 0.0, 0.004, 0.0, 0.0, 0.0);
  ASSERT_LT(origin_behind(2, 2), 0.0);
  for (const Eigen::Vector2d& c : ref_corners_) {
    ASSERT_GT(origin_behind.row(2).dot(c.homogeneous()), 0.0);
  }
  const EsmResult behind = tracker.track(current, origin_behind);
  EXPECT_EQ(behind.status, TrackStatus::lost);
  EXPECT_EQ(behind.iterations, 0);
}

// The reference poster is 300 × 380 px (√area 338 px): level l shows it 338 · 2^−l px across.
TEST_F(EsmTrackerTest, UsesAsManyPyramidLevelsAsKeepThePosterSixteenPixelsAcross) {
  EXPECT_EQ(pyramid_levels_for_poster(Eigen::Matrix3d::Identity(), ref_corners_, 16.0, 3), 3);  // 338, 169, 84 px
  EXPECT_EQ(pyramid_levels_for_poster(Eigen::Matrix3d::Identity(), ref_corners_, 16.0, 6), 5);  // … 42, 21 px
  const Eigen::Matrix3d tenth = view_change(0.1, 0.0, 0.0, 0.0, 0.0, 0.0);  // 34 px: 34, 17 px
  EXPECT_EQ(pyramid_levels_for_poster(tenth, ref_corners_, 16.0, 3), 2);
  const Eigen::Matrix3d twentieth = view_change(0.05, 0.0, 0.0, 0.0, 0.0, 0.0);  // 17 px: one level
  EXPECT_EQ(pyramid_levels_for_poster(twentieth, ref_corners_, 16.0, 3), 1);
  EXPECT_EQ(pyramid_levels_for_poster(view_change(0.01, 0.0, 0.0, 0.0, 0.0, 0.0), ref_corners_, 16.0, 3), 1);
  EXPECT_THROW(pyramid_levels_for_poster(tenth, ref_corners_, 0.0, 3), InputError);
  EXPECT_THROW(pyramid_levels_for_poster(tenth, ref_corners_, 16.0, 0), InputError);
}

TEST_F(EsmTrackerTest, ReportsALostTrackWhenThePosterLeavesTheImage) {
  EsmTracker tracker(reference_, ref_corners_);
  const Eigen::Matrix3d truth = view_change(1.0, 0.0, 0.0, 0.0, 420.0, 0.0);  // under 10 % still visible
  const EsmResult result = tracker.track(view(truth), truth);
  EXPECT_EQ(result.status, TrackStatus::lost);
}

TEST_F(EsmTrackerTest, ReportsALostTrackWhenThePosterIsOccluded) {
  EsmTracker tracker(reference_, ref_corners_);
  const Eigen::Matrix3d truth = view_change(0.9, 0.0, 0.0, 0.0, 0.0, 0.0);
  cv::Mat current = view(truth);
  // Another textured object (a box in front of the poster) hides 70 % of it.
  const cv::Mat box = procedural_poster(640, 480, 1234);
  const cv::Rect hidden(0, 0, 370, 480);
  box(hidden).copyTo(current(hidden));
  const EsmResult result = tracker.track(current, truth);
  EXPECT_EQ(result.status, TrackStatus::lost);
  EXPECT_LT(result.zncc, 0.7);
}

// graf1's car in miniature: a textured box covers a fifth of the poster in the current image only. Least
// squares is pulled by it; Tukey's biweight gives its pixels no weight and stays sub-pixel.
TEST_F(EsmTrackerTest, TheRobustCostIgnoresAnOccluderThatLeastSquaresFollows) {
  const Eigen::Matrix3d truth = view_change(0.9, 0.05, 1e-4, 0.0, 10.0, -5.0);
  cv::Mat current = view(truth, 1.0);
  const cv::Mat box = procedural_poster(640, 480, 4321);
  const cv::Rect hidden(180, 250, 140, 160);  // bottom-left part of the poster's image
  box(hidden).copyTo(current(hidden));
  const Eigen::Matrix3d guess = view_change(0.91, 0.04, 1e-4, 0.0, 12.0, -3.0);
  EsmTracker plain(reference_, ref_corners_);
  EsmTracker robust(reference_, ref_corners_, EsmParams{.robust_cutoff = 4.685});
  const EsmResult least_squares = plain.track(current, guess);
  const EsmResult tukey = robust.track(current, guess);
  EXPECT_EQ(tukey.status, TrackStatus::tracked);
  EXPECT_LT(corner_error(tukey.cur_H_ref, truth), 0.3);
  EXPECT_GT(corner_error(least_squares.cur_H_ref, truth), 2.0 * corner_error(tukey.cur_H_ref, truth));
}

TEST_F(EsmTrackerTest, ReportsALostTrackWhereThereIsNoPoster) {
  EsmTracker tracker(reference_, ref_corners_);
  const cv::Mat elsewhere = procedural_poster(640, 480, 555);
  const EsmResult result = tracker.track(elsewhere, Eigen::Matrix3d::Identity());
  EXPECT_EQ(result.status, TrackStatus::lost);
}

TEST_F(EsmTrackerTest, RejectsImagesThatAreNotGrey) {
  EXPECT_THAT([&] { EsmTracker(cv::Mat(), ref_corners_); }, ThrowsMessage<InputError>(HasSubstr("empty")));
  const cv::Mat colour(480, 640, CV_8UC3, cv::Scalar::all(0));
  EXPECT_THAT([&] { EsmTracker(colour, ref_corners_); }, ThrowsMessage<InputError>(HasSubstr("8-bit single-channel")));
  EsmTracker tracker(reference_, ref_corners_);
  EXPECT_THAT([&] { tracker.track(colour, Eigen::Matrix3d::Identity()); },
              ThrowsMessage<InputError>(HasSubstr("current image must be an 8-bit")));
}

TEST_F(EsmTrackerTest, RejectsCornersOutsideTheImageOrTooCloseTogether) {
  std::array<Eigen::Vector2d, 4> outside = ref_corners_;
  outside[1].x() = 700.0;
  EXPECT_THAT([&] { EsmTracker(reference_, outside); }, ThrowsMessage<InputError>(HasSubstr("inside the 640×480")));
  const std::array<Eigen::Vector2d, 4> tiny{Eigen::Vector2d(100, 100), Eigen::Vector2d(108, 100), Eigen::Vector2d(108, 108),
                                            Eigen::Vector2d(100, 108)};
  EXPECT_THAT([&] { EsmTracker(reference_, tiny); }, ThrowsMessage<InputError>(HasSubstr("too small to track")));
}

TEST(EsmParams, RejectsOutOfRangeValuesNamingTheKey) {
  EsmParams params;
  params.pyramid_levels = 0;
  EXPECT_THAT([&] { params.validate(); }, ThrowsMessage<ConfigError>(HasSubstr("esm.pyramid_levels: must be in [1, 6] (got 0)")));
  params = EsmParams{};
  params.min_visible_fraction = 0.0;
  EXPECT_THAT([&] { params.validate(); }, ThrowsMessage<ConfigError>(HasSubstr("esm.min_visible_fraction")));
  params = EsmParams{.robust_cutoff = 0.5};
  EXPECT_THAT([&] { params.validate(); }, ThrowsMessage<ConfigError>(HasSubstr("esm.robust_cutoff")));
}

}  // namespace
}  // namespace vsnav::vision
