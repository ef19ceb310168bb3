#include "vsnav/vision/freak.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <opencv2/core.hpp>

#include "vision/feature_pairs.hpp"
#include "vsnav/vision/synthetic_views.hpp"

namespace vsnav::vision {
namespace {

using testutil::feature_test_poster;

TEST(Freak, DescribesWith512LearnedPairs) {
  auto freak = make_freak_features();
  const Features f = freak->extract(feature_test_poster());
  ASSERT_GT(f.keypoints.size(), 100U);
  EXPECT_EQ(f.descriptors.cols, kFreakBytes);
  // The learned pairs have bits near ½ on average: the descriptor's bits are neither all set nor all clear.
  const double set_fraction = cv::norm(f.descriptors, cv::NORM_HAMMING) / (512.0 * f.descriptors.rows);
  EXPECT_GT(set_fraction, 0.35);
  EXPECT_LT(set_fraction, 0.65);
}

TEST(Freak, MatchesUnderRotationAndScale) {
  // The paper's claim: rotation invariance from the orientation pairs, scale invariance from the detector's
  // scale and the pattern scaled with it.
  auto freak = make_freak_features();
  for (const double rotation : {0.3, std::numbers::pi / 2}) {
    SCOPED_TRACE(rotation);
    const Eigen::Matrix3d H = testutil::similarity_about_centre(0.8, rotation);
    const cv::Mat view = render_view(feature_test_poster(), H, 640, 480, 1.0, 12);
    int correct = 0;
    EXPECT_GT(testutil::correct_match_fraction(*freak, feature_test_poster(), view, H, &correct), 0.75);  // 0.86–0.90 measured
    EXPECT_GT(correct, 150);
  }
}

TEST(Freak, IsDeterministic) {
  auto a = make_freak_features();
  auto b = make_freak_features();
  const Features fa = a->extract(feature_test_poster());
  const Features fb = b->extract(feature_test_poster());
  ASSERT_EQ(fa.descriptors.size(), fb.descriptors.size());
  EXPECT_EQ(cv::norm(fa.descriptors, fb.descriptors, cv::NORM_HAMMING), 0.0);
}

}  // namespace
}  // namespace vsnav::vision
