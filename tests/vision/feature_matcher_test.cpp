#include "vsnav/vision/feature_matcher.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <utility>

#include "vsnav/vision/synthetic_views.hpp"
#include "vsnav/error.hpp"

namespace vsnav::vision {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

struct Pair {
  Features ref;
  Features cur;
};

Pair features_of_a_view_pair(const std::string& name) {
  const cv::Mat poster = procedural_poster(640, 480, 5);
  Eigen::Matrix3d H = Eigen::Matrix3d::Identity();
  H << 0.9, -0.1, 40.0, 0.1, 0.9, 10.0, 0.0, 0.0, 1.0;
  const cv::Mat view = render_view(poster, H, 640, 480, 1.0, 6);
  auto extractor = make_feature_extractor(name);
  return {extractor->extract(poster), extractor->extract(view)};
}

std::set<std::pair<int, int>> as_pairs(const std::vector<cv::DMatch>& matches) {
  std::set<std::pair<int, int>> pairs;
  for (const cv::DMatch& m : matches) {
    pairs.emplace(m.queryIdx, m.trainIdx);
  }
  return pairs;
}

double overlap(const std::vector<cv::DMatch>& a, const std::vector<cv::DMatch>& b) {
  const auto pa = as_pairs(a);
  const auto pb = as_pairs(b);
  int common = 0;
  for (const auto& p : pa) {
    common += pb.count(p) > 0 ? 1 : 0;
  }
  return static_cast<double>(common) / static_cast<double>(std::max<std::size_t>(pa.size(), 1));
}

TEST(FeatureMatcher, FlannKdTreesAgreeWithBruteForceOnFloatDescriptors) {
  const Pair p = features_of_a_view_pair("sift");
  FeatureMatcher exact(p.ref, MatchParams{.matcher = MatcherKind::brute_force});
  FeatureMatcher approximate(p.ref, MatchParams{.matcher = MatcherKind::flann});
  const auto a = exact.match(p.cur);
  const auto b = approximate.match(p.cur);
  EXPECT_GT(a.size(), 50U);
  EXPECT_GT(overlap(a, b), 0.9);  // 64 leaves checked: approximate search misses a few neighbours
}

TEST(FeatureMatcher, FlannLshAgreesMostlyWithBruteForceOnBinaryDescriptors) {
  const Pair p = features_of_a_view_pair("orb");
  FeatureMatcher exact(p.ref, MatchParams{.matcher = MatcherKind::brute_force});
  FeatureMatcher approximate(p.ref, MatchParams{.matcher = MatcherKind::flann});
  const auto a = exact.match(p.cur);
  const auto b = approximate.match(p.cur);
  EXPECT_GT(a.size(), 50U);
  EXPECT_GT(overlap(a, b), 0.7);  // LSH is coarser than k-d trees; the ratio test keeps the clear cases
}

// Our exhaustive Hamming search (with the cascade's early exit) must find exactly OpenCV's two nearest
// distances, for 32-byte (ORB), 64-byte (FREAK) and odd-length (AKAZE's 61 bytes) descriptors.
TEST(FeatureMatcher, ExhaustiveBinaryMatchingFindsExactlyTheTwoNearestDistances) {
  for (const std::string name : {"orb", "freak", "akaze"}) {
    SCOPED_TRACE(name);
    const Pair p = features_of_a_view_pair(name);
    FeatureMatcher ours(p.ref, MatchParams{.ratio = 1.0});
    const auto matches = ours.match(p.cur);
    cv::BFMatcher opencv(cv::NORM_HAMMING);
    std::vector<std::vector<cv::DMatch>> nearest;
    opencv.knnMatch(p.cur.descriptors, p.ref.descriptors, nearest, 2);
    ASSERT_EQ(matches.size(), nearest.size());
    ASSERT_GT(matches.size(), 100U);
    for (std::size_t i = 0; i < matches.size(); ++i) {
      EXPECT_EQ(matches[i].distance, nearest[i][0].distance);
    }
    // The ratio test then needs the second distance: the same matches survive it as with OpenCV's.
    FeatureMatcher ratio_tested(p.ref, MatchParams{.ratio = 0.8});
    std::size_t opencv_kept = 0;
    for (const auto& n : nearest) {
      opencv_kept += n.size() == 2 && n[0].distance < 0.8f * n[1].distance ? 1 : 0;
    }
    EXPECT_EQ(ratio_tested.match(p.cur).size(), opencv_kept);
  }
}

TEST(FeatureMatcher, ComparesSurfFeaturesOnlyWithFeaturesOfTheSameLaplacianSign) {
  const Pair p = features_of_a_view_pair("surf");
  ASSERT_EQ(p.ref.laplacian_sign.size(), p.ref.keypoints.size());
  ASSERT_EQ(p.cur.laplacian_sign.size(), p.cur.keypoints.size());
  const auto positive = std::count(p.ref.laplacian_sign.begin(), p.ref.laplacian_sign.end(), 1);
  EXPECT_GT(positive, 0.2 * static_cast<double>(p.ref.keypoints.size()));  // both signs are common
  EXPECT_LT(positive, 0.8 * static_cast<double>(p.ref.keypoints.size()));
  FeatureMatcher gated(p.ref, MatchParams{.ratio = 1.0});
  const auto matches = gated.match(p.cur);
  ASSERT_EQ(matches.size(), p.cur.keypoints.size());
  // Each match is the exact nearest neighbour among the reference features of the query's sign.
  cv::Mat same_sign(p.cur.descriptors.rows, p.ref.descriptors.rows, CV_8U);
  for (int q = 0; q < same_sign.rows; ++q) {
    for (int r = 0; r < same_sign.cols; ++r) {
      same_sign.at<std::uint8_t>(q, r) = p.cur.laplacian_sign[static_cast<std::size_t>(q)] ==
                                                 p.ref.laplacian_sign[static_cast<std::size_t>(r)]
                                             ? 1
                                             : 0;
    }
  }
  cv::BFMatcher opencv(cv::NORM_L2);
  std::vector<cv::DMatch> expected;
  opencv.match(p.cur.descriptors, p.ref.descriptors, expected, same_sign);
  for (std::size_t i = 0; i < matches.size(); ++i) {
    EXPECT_EQ(matches[i].queryIdx, expected[i].queryIdx);
    EXPECT_EQ(p.cur.laplacian_sign[static_cast<std::size_t>(matches[i].queryIdx)],
              p.ref.laplacian_sign[static_cast<std::size_t>(matches[i].trainIdx)]);
    EXPECT_NEAR(matches[i].distance, expected[i].distance, 1e-5);
  }
  // Without signs on the current side every reference feature is a candidate again.
  Features unsigned_cur = p.cur;
  unsigned_cur.laplacian_sign.clear();
  FeatureMatcher plain(p.ref, MatchParams{.ratio = 1.0});
  std::vector<cv::DMatch> everywhere;
  opencv.match(p.cur.descriptors, p.ref.descriptors, everywhere);
  const auto ungated = plain.match(unsigned_cur);
  for (std::size_t i = 0; i < ungated.size(); ++i) {
    EXPECT_NEAR(ungated[i].distance, everywhere[i].distance, 1e-5);
  }
}

TEST(FeatureMatcher, TheRatioTestKeepsFewerMatches) {
  const Pair p = features_of_a_view_pair("orb");
  FeatureMatcher strict(p.ref, MatchParams{.ratio = 0.6});
  FeatureMatcher none(p.ref, MatchParams{.ratio = 1.0});
  EXPECT_LT(strict.match(p.cur).size(), none.match(p.cur).size());
  EXPECT_EQ(none.match(p.cur).size(), p.cur.keypoints.size());  // no test: every query keeps its neighbour
}

TEST(FeatureMatcher, CrossCheckKeepsOnlyMutualNearestNeighbours) {
  const Pair p = features_of_a_view_pair("orb");
  FeatureMatcher checked(p.ref, MatchParams{.ratio = 1.0, .cross_check = true});
  const auto matches = checked.match(p.cur);
  EXPECT_GT(matches.size(), 50U);
  EXPECT_LT(matches.size(), p.cur.keypoints.size());
  cv::BFMatcher reverse(cv::NORM_HAMMING);
  std::vector<cv::DMatch> back;
  reverse.match(p.ref.descriptors, p.cur.descriptors, back);
  for (const cv::DMatch& m : matches) {
    EXPECT_EQ(back[static_cast<std::size_t>(m.trainIdx)].trainIdx, m.queryIdx);
  }
}

TEST(FeatureMatcher, RejectsDescriptorsOfAnotherKind) {
  const Pair orb = features_of_a_view_pair("orb");
  const Pair sift = features_of_a_view_pair("sift");
  FeatureMatcher matcher(orb.ref);
  EXPECT_THAT([&] { matcher.match(sift.cur); }, ThrowsMessage<InputError>(HasSubstr("differ in type or length")));
}

TEST(FeatureMatcher, NeedsReferenceFeatures) {
  EXPECT_THAT([] { FeatureMatcher matcher{Features{}}; }, ThrowsMessage<InputError>(HasSubstr("reference has no features")));
}

TEST(MatchParams, RejectsARatioOutsideTheUnitInterval) {
  EXPECT_THAT([] { MatchParams{.ratio = 1.5}.validate(); }, ThrowsMessage<ConfigError>(HasSubstr("matching.ratio")));
}

TEST(MatcherKind, RoundTripsThroughItsName) {
  EXPECT_EQ(matcher_kind_from_string(to_string(MatcherKind::flann)), MatcherKind::flann);
  EXPECT_EQ(matcher_kind_from_string(to_string(MatcherKind::brute_force)), MatcherKind::brute_force);
  EXPECT_THAT([] { matcher_kind_from_string("kd"); }, ThrowsMessage<InputError>(HasSubstr("brute-force or flann")));
}

}  // namespace
}  // namespace vsnav::vision
