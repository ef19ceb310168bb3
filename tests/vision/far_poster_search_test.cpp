#include "vsnav/vision/far_poster_search.hpp"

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

// The 300 px poster shrunk to 0.08 of its size (24 px wide) at a few places in the frame: the strongest
// candidate puts every corner within the search's own resolution (3 px: a pixel of the quarter-size frame
// its template is correlated on, plus half a width step of scale, 10 % of 24 px at the far corner).
TEST(FarPosterSearch, ItsStrongestCandidateIsWithinAFewPixelsOfAFarPoster) {
  const LandmarkScene scene;
  const FarPosterSearch search(scene.reference, scene.ref_corners);
  for (const auto& [dx, dy] : {std::pair{0.0, 0.0}, std::pair{-200.0, 120.0}, std::pair{250.0, -150.0}}) {
    const Eigen::Matrix3d truth = LandmarkScene::view_change(0.08, 0.0, 0.0, 0.0, dx, dy);
    const std::vector<FarCandidate> found = search.candidates(scene.view(truth));
    ASSERT_FALSE(found.empty());
    EXPECT_GE(found.front().score, search.params().min_score);
    EXPECT_LT(scene.corner_error(found.front().cur_H_ref, truth), 3.0) << dx << ", " << dy;
  }
}

TEST(FarPosterSearch, ReturnsCandidatesStrongestFirstAndApart) {
  const LandmarkScene scene;
  FarSearchParams params;
  params.min_score = 0.05;  // low, so that background peaks become candidates too
  params.max_candidates = 5;
  const FarPosterSearch search(scene.reference, scene.ref_corners, params);
  const std::vector<FarCandidate> found =
      search.candidates(scene.view(LandmarkScene::view_change(0.1, 0.0, 0.0, 0.0, 0.0, 0.0)));
  ASSERT_EQ(found.size(), 5U);
  for (std::size_t i = 1; i < found.size(); ++i) {
    EXPECT_LE(found[i].score, found[i - 1].score);
    for (std::size_t j = 0; j < i; ++j) {
      const Eigen::Vector2d a = found[i].cur_H_ref.topRightCorner<2, 1>();
      const Eigen::Vector2d b = found[j].cur_H_ref.topRightCorner<2, 1>();
      EXPECT_GT((a - b).norm(), 3.0);  // at least half of the narrowest template (7 px) apart, give or take scale
    }
  }
}

TEST(FarPosterSearch, FindsNoCandidateInAFlatImage) {
  const LandmarkScene scene;
  const FarPosterSearch search(scene.reference, scene.ref_corners);
  EXPECT_TRUE(search.candidates(cv::Mat(480, 640, CV_8UC1, cv::Scalar(90))).empty());
}

TEST(FarPosterSearch, RejectsAColourFrame) {
  const LandmarkScene scene;
  const FarPosterSearch search(scene.reference, scene.ref_corners);
  EXPECT_THAT([&] { search.candidates(cv::Mat(480, 640, CV_8UC3, cv::Scalar(0, 0, 0))); },
              ThrowsMessage<InputError>(HasSubstr("8-bit grey")));
}

TEST(FarPosterSearch, RejectsAReferencePosterNarrowerThanItsNarrowestTemplate) {
  const LandmarkScene scene;
  const Quad tiny{Eigen::Vector2d(100, 100), Eigen::Vector2d(110, 100), Eigen::Vector2d(110, 114), Eigen::Vector2d(100, 114)};
  EXPECT_THAT([&] { FarPosterSearch(scene.reference, tiny); },
              ThrowsMessage<InputError>(HasSubstr("narrower than detector.far_search.min_width_px = 18")));
}

TEST(FarSearchParams, NamesTheOffendingKeyAndItsRange) {
  const auto rejects = [](FarSearchParams params, const std::string& message) {
    EXPECT_THAT([&] { params.validate(); }, ThrowsMessage<ConfigError>(HasSubstr(message)));
  };
  rejects({.min_width_px = 4.0}, "detector.far_search.min_width_px: must be in [8, 4096]");
  rejects({.max_width_px = 10.0}, "detector.far_search.max_width_px: must be >= min_width_px = 18 px (got 10)");
  rejects({.width_step = 1.0}, "detector.far_search.width_step: must be in (1, 2]");
  rejects({.compressions = {}}, "detector.far_search.compressions");
  rejects({.compressions = {1.2}}, "detector.far_search.compressions: must be in (0, 1]");
  rejects({.min_template_px = 2.0}, "detector.far_search.min_template_px: must be in [4, 64]");
  rejects({.min_score = 1.0}, "detector.far_search.min_score: must be in (0, 1)");
  rejects({.max_candidates = 0}, "detector.far_search.max_candidates: must be >= 1");
  rejects({.min_zncc = 1.0}, "detector.far_search.min_zncc: must be in (0, 1)");
}

}  // namespace
}  // namespace vsnav::vision
