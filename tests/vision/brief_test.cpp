#include "vsnav/vision/brief.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "vsnav/vision/synthetic_views.hpp"
#include "vision/feature_pairs.hpp"

namespace vsnav::vision {
namespace {

using testutil::feature_test_poster;

TEST(Brief, IsDeterministic) {
  auto a = make_brief_features();
  auto b = make_brief_features();
  const Features fa = a->extract(feature_test_poster());
  const Features fb = b->extract(feature_test_poster());
  ASSERT_EQ(fa.descriptors.size(), fb.descriptors.size());
  EXPECT_EQ(cv::norm(fa.descriptors, fb.descriptors, cv::NORM_HAMMING), 0.0);
}

TEST(Brief, DescriptorsSurviveAMonotonicIlluminationChange) {
  // Intensity comparisons are invariant to a monotonic grey-level change; only near-ties flip (rounding).
  cv::Mat darker;
  feature_test_poster().convertTo(darker, CV_8U, 0.7, 20.0);
  std::vector<cv::KeyPoint> keypoints;
  cv::FAST(feature_test_poster(), keypoints, 20, true);
  std::vector<cv::KeyPoint> same = keypoints;
  cv::Mat s1;
  cv::Mat s2;
  cv::GaussianBlur(feature_test_poster(), s1, cv::Size(9, 9), 2.0);
  cv::GaussianBlur(darker, s2, cv::Size(9, 9), 2.0);
  const cv::Mat d1 = compute_brief_descriptors(s1, keypoints);
  const cv::Mat d2 = compute_brief_descriptors(s2, same);
  ASSERT_EQ(d1.rows, d2.rows);
  ASSERT_GT(d1.rows, 100);
  const double mean_bits = cv::norm(d1, d2, cv::NORM_HAMMING) / d1.rows;
  EXPECT_LT(mean_bits, 8.0);  // of 256; unrelated descriptors differ by ~128
}

TEST(Brief, DropsKeypointsWhosePatchLeavesTheImage) {
  std::vector<cv::KeyPoint> keypoints{cv::KeyPoint(5.0f, 5.0f, 7.0f), cv::KeyPoint(320.0f, 240.0f, 7.0f),
                                      cv::KeyPoint(630.0f, 100.0f, 7.0f)};
  const cv::Mat descriptors = compute_brief_descriptors(feature_test_poster(), keypoints);
  ASSERT_EQ(keypoints.size(), 1U);
  EXPECT_EQ(keypoints[0].pt, cv::Point2f(320.0f, 240.0f));
  EXPECT_EQ(descriptors.rows, 1);
  EXPECT_EQ(descriptors.cols, kBriefBytes);
}

// The paper's finding: BRIEF matches well under small in-plane rotations and falls apart beyond ~30°
// (it has no orientation).
TEST(Brief, MatchesUnderSmallRotationsAndNotUnderLargeOnes) {
  auto brief = make_brief_features();
  const auto fraction_at = [&](double degrees) {
    const Eigen::Matrix3d H = testutil::similarity_about_centre(0.95, degrees * 3.14159265358979 / 180.0);
    const cv::Mat view = render_view(feature_test_poster(), H, 640, 480, 1.0, 9);
    int correct = 0;
    return testutil::correct_match_fraction(*brief, feature_test_poster(), view, H, &correct);
  };
  EXPECT_GT(fraction_at(5.0), 0.7);
  EXPECT_LT(fraction_at(60.0), 0.2);
}

}  // namespace
}  // namespace vsnav::vision
