#include "vsnav/vision/stereo_matching.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "support/random.hpp"
#include "vsnav/error.hpp"

namespace vsnav::vision {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using testutil::Rng;

// Binary features at given positions with the given 256-bit descriptors.
Features binary_features(const std::vector<cv::Point2f>& points, const cv::Mat& descriptors) {
  Features f;
  f.type = DescriptorType::binary_hamming;
  for (const cv::Point2f& p : points) {
    f.keypoints.emplace_back(p, 7.0f);
  }
  f.descriptors = descriptors.clone();
  return f;
}

cv::Mat random_descriptors(int rows, Rng& rng) {
  cv::Mat d(rows, 32, CV_8U);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < 32; ++c) {
      d.at<uchar>(r, c) = static_cast<uchar>(byte(rng));
    }
  }
  return d;
}

// The same descriptors with `bits` random bits flipped in each (what another view of the feature looks like).
cv::Mat perturbed(const cv::Mat& descriptors, int bits, Rng& rng) {
  cv::Mat d = descriptors.clone();
  std::uniform_int_distribution<int> bit(0, 255);
  for (int r = 0; r < d.rows; ++r) {
    for (int b = 0; b < bits; ++b) {
      const int k = bit(rng);
      d.at<uchar>(r, k / 8) ^= static_cast<uchar>(1 << (k % 8));
    }
  }
  return d;
}

TEST(StereoMatcher, MatchesAlongRowsWithinTheDisparityRangeInBothDirections) {
  Rng rng(1);
  const int n = 400;
  std::vector<cv::Point2f> left_points;
  std::vector<cv::Point2f> right_points;
  for (int i = 0; i < n; ++i) {
    const float u = static_cast<float>(testutil::uniform(rng, 130.0, 630.0));
    const float v = static_cast<float>(testutil::uniform(rng, 10.0, 470.0));
    const float d = static_cast<float>(testutil::uniform(rng, 2.0, 110.0));
    left_points.emplace_back(u, v);
    right_points.emplace_back(u - d, v + static_cast<float>(testutil::uniform(rng, -1.0, 1.0)));
  }
  const cv::Mat descriptors = random_descriptors(n, rng);
  const Features left = binary_features(left_points, descriptors);
  const Features right = binary_features(right_points, perturbed(descriptors, 20, rng));
  StereoMatcher matcher;
  std::vector<int> left_to_right;
  std::vector<int> right_to_left;
  matcher.match_along_rows(left, right, StereoSide::left, left_to_right);
  matcher.match_along_rows(right, left, StereoSide::right, right_to_left);
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(left_to_right[i], i);
    EXPECT_EQ(right_to_left[i], i);
  }
}

TEST(StereoMatcher, RefusesMatchesOffTheRowOrOutsideTheDisparityRange) {
  Rng rng(2);
  const cv::Mat descriptors = random_descriptors(4, rng);
  // Right points: on the row but d = 0.5 px (< min), d = 130 px (> max), 3 px off the row, and a good one.
  const Features left = binary_features({{300, 100}, {300, 200}, {300, 300}, {300, 400}}, descriptors);
  const Features right = binary_features({{299.5f, 100}, {170, 200}, {280, 303}, {280, 400.5f}}, descriptors);
  StereoMatcher matcher;
  std::vector<int> match;
  matcher.match_along_rows(left, right, StereoSide::left, match);
  EXPECT_THAT(match, ElementsAre(-1, -1, -1, 3));
}

TEST(StereoMatcher, RefusesAnAmbiguousMatch) {
  Rng rng(3);
  const cv::Mat descriptor = random_descriptors(1, rng);
  cv::Mat twice;
  cv::vconcat(descriptor, descriptor, twice);
  const Features left = binary_features({{300, 100}}, descriptor);
  const Features right = binary_features({{280, 100}, {250, 100}}, twice);  // two equally good candidates
  StereoMatcher matcher;
  std::vector<int> match;
  matcher.match_along_rows(left, right, StereoSide::left, match);
  EXPECT_THAT(match, ElementsAre(-1));
  StereoMatcher no_ratio_test(StereoMatchParams{.ratio = 1.0});
  no_ratio_test.match_along_rows(left, right, StereoSide::left, match);
  EXPECT_NE(match[0], -1);
}

TEST(StereoMatcher, MatchesConsecutiveImagesWithinTheFlowRadius) {
  Rng rng(4);
  const cv::Mat descriptors = random_descriptors(2, rng);
  const Features before = binary_features({{100, 100}, {400, 300}}, descriptors);
  const Features after = binary_features({{150, 130}, {400, 395}}, perturbed(descriptors, 10, rng));
  StereoMatcher matcher(StereoMatchParams{.max_flow_px = 80.0});
  std::vector<int> match;
  matcher.match_within_flow(before, after, match);
  EXPECT_THAT(match, ElementsAre(0, -1));  // the second moved 95 px
}

TEST(StereoMatcher, RejectsFeaturesOfAnotherDescriptorType) {
  Rng rng(5);
  const Features binary = binary_features({{10, 10}}, random_descriptors(1, rng));
  Features floats;
  floats.type = DescriptorType::float_l2;
  floats.keypoints.emplace_back(cv::Point2f(5, 10), 7.0f);
  floats.descriptors = cv::Mat::zeros(1, 128, CV_32F);
  StereoMatcher matcher;
  std::vector<int> match;
  EXPECT_THAT([&] { matcher.match_along_rows(binary, floats, StereoSide::left, match); },
              ThrowsMessage<InputError>(HasSubstr("descriptor type")));
}

TEST(StereoMatcher, AnImageWithoutFeaturesMatchesNothingWhateverItsEmptyDescriptorsType) {
  // ORB on a blank wall returns no keypoints and an untyped empty matrix: no match, not an error.
  Rng rng(7);
  const Features binary = binary_features({{10, 10}, {40, 12}}, random_descriptors(2, rng));
  Features none;
  none.type = binary.type;
  StereoMatcher matcher;
  std::vector<int> match;
  matcher.match_along_rows(binary, none, StereoSide::left, match);
  EXPECT_THAT(match, ElementsAre(-1, -1));
  matcher.match_within_flow(none, binary, match);
  EXPECT_TRUE(match.empty());
}

TEST(CloseCircles, KeepsOnlyTheCirclesThatComeBackToTheirStart) {
  Rng rng(6);
  // Feature i of an image sits at (base + i, base): the pixels say which features a correspondence joined.
  const auto features = [&](float base) {
    return binary_features({{base, base}, {base + 1, base}, {base + 2, base}}, random_descriptors(3, rng));
  };
  const Features prev_left = features(100);
  const Features prev_right = features(200);
  const Features cur_left = features(300);
  const Features cur_right = features(400);
  // prev-left 0 → cur-left 1 → cur-right 2 → prev-right 0 → prev-left 0: closes.
  // prev-left 1 → cur-left 0 → cur-right 0 → prev-right 1 → prev-left 2: ends elsewhere.
  // prev-left 2 has no match in the current left image.
  const std::vector<int> prev_left_to_cur_left{1, 0, -1};
  const std::vector<int> cur_left_to_cur_right{0, 2, 1};
  const std::vector<int> cur_right_to_prev_right{1, 2, 0};
  const std::vector<int> prev_right_to_prev_left{0, 2, 1};
  std::vector<StereoCorrespondence> correspondences;
  close_circles(prev_left, prev_right, cur_left, cur_right,
                {prev_left_to_cur_left, cur_left_to_cur_right, cur_right_to_prev_right, prev_right_to_prev_left},
                correspondences);
  ASSERT_EQ(correspondences.size(), 1u);
  EXPECT_EQ(correspondences[0].prev_left, Eigen::Vector2d(100, 100));
  EXPECT_EQ(correspondences[0].prev_right, Eigen::Vector2d(200, 200));
  EXPECT_EQ(correspondences[0].cur_left, Eigen::Vector2d(301, 300));
  EXPECT_EQ(correspondences[0].cur_right, Eigen::Vector2d(402, 400));
}

TEST(CloseCircles, RejectsLegsOfTheWrongLength) {
  Rng rng(7);
  const Features one = binary_features({{1, 1}}, random_descriptors(1, rng));
  const std::vector<int> leg{0};
  const std::vector<int> too_long{0, 0};
  std::vector<StereoCorrespondence> correspondences;
  EXPECT_THAT([&] { close_circles(one, one, one, one, {leg, too_long, leg, leg}, correspondences); },
              ThrowsMessage<InputError>(HasSubstr("one entry per feature")));
}

TEST(StereoMatchParams, NamesTheFieldThatIsOutOfRange) {
  const auto rejects = [](StereoMatchParams params, const char* field) {
    EXPECT_THAT([&] { params.validate(); }, ThrowsMessage<ConfigError>(HasSubstr(field)));
  };
  rejects({.ratio = 0.0}, "stereo_odometry.matching.ratio");
  rejects({.min_disparity_px = 0.0}, "stereo_odometry.matching.min_disparity_px");
  rejects({.min_disparity_px = 10.0, .max_disparity_px = 5.0}, "stereo_odometry.matching.max_disparity_px");
  rejects({.row_tolerance_px = -1.0}, "stereo_odometry.matching.row_tolerance_px");
  rejects({.max_flow_px = 0.0}, "stereo_odometry.matching.max_flow_px");
  EXPECT_NO_THROW(StereoMatchParams{}.validate());
}

}  // namespace
}  // namespace vsnav::vision
