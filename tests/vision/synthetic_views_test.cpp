#include "vsnav/vision/synthetic_views.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "vsnav/error.hpp"

namespace vsnav::vision {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(ProceduralPoster, IsReproducibleFromItsSeedAndTextured) {
  const cv::Mat a = procedural_poster(200, 150, 5);
  const cv::Mat b = procedural_poster(200, 150, 5);
  const cv::Mat c = procedural_poster(200, 150, 6);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_L1) / a.total(), 10.0);  // another seed, another poster
  cv::Scalar mean;
  cv::Scalar spread;
  cv::meanStdDev(a, mean, spread);
  EXPECT_GT(spread[0], 25.0);  // texture to track and to describe
}

TEST(ProceduralPoster, RejectsATinySize) {
  EXPECT_THAT([] { procedural_poster(8, 100, 1); }, ThrowsMessage<InputError>(HasSubstr("at least 16 × 16")));
}

TEST(RenderView, ShowsThePosterWhereTheHomographyPutsIt) {
  const cv::Mat poster = procedural_poster(200, 150, 5);
  Eigen::Matrix3d H = Eigen::Matrix3d::Identity();
  H(0, 2) = 100.0;
  H(1, 2) = 60.0;
  const cv::Mat view = render_view(poster, H, 640, 480, 0.0, 1);
  // An integer shift: the supersampled rendering averages back onto the same pixels (inside, away from
  // the poster's border, where the 2 × 2 area average meets the background).
  const cv::Mat inside = view(cv::Rect(102, 62, 196, 146));
  const cv::Mat expected = poster(cv::Rect(2, 2, 196, 146));
  EXPECT_LT(cv::norm(inside, expected, cv::NORM_L1) / inside.total(), 1.0);  // grey levels, mean absolute
  const auto corners = poster_corners_in_view(poster, H);
  EXPECT_NEAR(corners[2].x(), 299.0, 1e-12);
  EXPECT_NEAR(corners[2].y(), 209.0, 1e-12);
}

}  // namespace
}  // namespace vsnav::vision
