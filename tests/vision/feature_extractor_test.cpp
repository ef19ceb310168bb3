#include "vsnav/vision/feature_extractor.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "vsnav/vision/synthetic_views.hpp"
#include "vision/feature_pairs.hpp"
#include "vsnav/error.hpp"
#include "vsnav/vision/feature_matcher.hpp"

namespace vsnav::vision {
namespace {

using testutil::correct_match_fraction;
using testutil::feature_test_poster;
using testutil::similarity_about_centre;

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

class EveryFeature : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryFeature, DescribesEveryKeypointWithTheAdvertisedDescriptorType) {
  auto extractor = make_feature_extractor(GetParam());
  EXPECT_EQ(extractor->name(), GetParam());
  const Features f = extractor->extract(feature_test_poster());
  EXPECT_GT(f.keypoints.size(), 50U);
  EXPECT_EQ(f.descriptors.rows, static_cast<int>(f.keypoints.size()));
  EXPECT_EQ(f.type, extractor->descriptor_type());
  EXPECT_EQ(f.descriptors.type(), f.type == DescriptorType::float_l2 ? CV_32F : CV_8U);
}

// Found by the navigator harness: ORB asserted (a cv::Exception out of Navigator::step) on a frame one pixel
// wide, whose image pyramid has levels of no pixels. Every method takes frames of any size, down to 1 × 1.
TEST_P(EveryFeature, TakesFramesOfAnySizeDownToOnePixel) {
  auto extractor = make_feature_extractor(GetParam());
  for (const cv::Size size : {cv::Size(1, 1), cv::Size(1, 240), cv::Size(320, 1), cv::Size(2, 2), cv::Size(3, 200),
                              cv::Size(7, 9), cv::Size(15, 15), cv::Size(16, 16), cv::Size(31, 40), cv::Size(48, 48),
                              cv::Size(64, 20)}) {
    cv::Mat frame;
    cv::resize(feature_test_poster()(cv::Rect(200, 150, 160, 120)), frame, size, 0.0, 0.0, cv::INTER_AREA);
    const Features f = extractor->extract(frame);
    EXPECT_EQ(f.descriptors.rows, static_cast<int>(f.keypoints.size())) << size;
    EXPECT_EQ(f.type, extractor->descriptor_type());
  }
}

TEST_P(EveryFeature, FindsKeypointsOnlyInsideTheMask) {
  auto extractor = make_feature_extractor(GetParam());
  cv::Mat mask = cv::Mat::zeros(feature_test_poster().size(), CV_8UC1);
  mask(cv::Rect(100, 100, 300, 200)).setTo(255);
  const Features f = extractor->extract(feature_test_poster(), mask);
  EXPECT_GT(f.keypoints.size(), 10U);
  for (const cv::KeyPoint& k : f.keypoints) {
    EXPECT_TRUE(cv::Rect2f(99.5f, 99.5f, 301.0f, 201.0f).contains(k.pt)) << k.pt;
  }
}

TEST_P(EveryFeature, MatchesMostlyCorrectlyUnderAModerateSimilarity) {
  auto extractor = make_feature_extractor(GetParam());
  // MSER + SIFT and BRIEF are upright (no orientation is assigned): a small rotation only.
  const double rotation = (GetParam() == "mser" || GetParam() == "brief") ? 0.03 : 0.5;
  const Eigen::Matrix3d cur_H_ref = similarity_about_centre(0.8, rotation);
  const cv::Mat cur = render_view(feature_test_poster(), cur_H_ref, 640, 480, 1.0, 4);
  int correct = 0;
  const double fraction = correct_match_fraction(*extractor, feature_test_poster(), cur, cur_H_ref, &correct);
  EXPECT_GT(correct, 30);
  EXPECT_GT(fraction, 0.6);  // the ratio test leaves mostly true matches on a textured poster
}

INSTANTIATE_TEST_SUITE_P(Names, EveryFeature, ::testing::Values("sift", "orb", "brisk", "akaze", "mser", "brief", "surf", "freak"),
                         [](const ::testing::TestParamInfo<std::string>& param_info) { return param_info.param; });

TEST(MakeFeatureExtractor, NamesTheAvailableMethodsForAnUnknownName) {
  EXPECT_THAT([] { make_feature_extractor("harris"); },
              ThrowsMessage<InputError>(HasSubstr("available: sift, orb, brisk, akaze, mser, brief, surf, freak")));
}

TEST(MakeFeatureExtractor, RejectsANegativeFeatureCount) {
  EXPECT_THAT([] { make_feature_extractor("orb", FeatureParams{.max_features = -1}); },
              ThrowsMessage<ConfigError>(HasSubstr("features.max_features")));
}

TEST(FeatureExtractor, KeepsAtMostTheRequestedNumberOfKeypoints) {
  const cv::Mat poster = procedural_poster(640, 480, 3);
  for (const char* name : {"orb", "brisk", "akaze", "brief", "surf", "freak"}) {
    auto extractor = make_feature_extractor(name, FeatureParams{.max_features = 40});
    EXPECT_LE(extractor->extract(poster).keypoints.size(), 40U) << name;
  }
}

TEST(FeatureExtractor, RejectsAColourImage) {
  auto extractor = make_feature_extractor("orb");
  const cv::Mat colour(100, 100, CV_8UC3, cv::Scalar::all(0));
  EXPECT_THAT([&] { extractor->extract(colour); }, ThrowsMessage<InputError>(HasSubstr("8-bit single-channel")));
}

}  // namespace
}  // namespace vsnav::vision
