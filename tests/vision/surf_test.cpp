#include "vsnav/vision/surf.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numbers>
#include <opencv2/core.hpp>

#include "vision/feature_pairs.hpp"
#include "vsnav/error.hpp"
#include "vsnav/vision/synthetic_views.hpp"

namespace vsnav::vision {
namespace {

using testutil::feature_test_poster;

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Repeatability (Mikolajczyk & Schmid): the fraction of reference keypoints, mapped by the truth, that have a
// keypoint of the other image within 2 px and within 30 % of the expected scale. Only keypoints that the other
// image can detect count: inside it, and expected at a size of at least `min_size` px there.
double repeatability(const Features& ref, const Features& cur, const Eigen::Matrix3d& cur_H_ref, double scale,
                     double min_size) {
  int repeated = 0;
  int candidates = 0;
  for (const cv::KeyPoint& r : ref.keypoints) {
    const Eigen::Vector2d mapped = (cur_H_ref * Eigen::Vector3d(r.pt.x, r.pt.y, 1.0)).hnormalized();
    if (mapped.x() < 30 || mapped.y() < 30 || mapped.x() > 610 || mapped.y() > 450 || r.size * scale < min_size) {
      continue;
    }
    ++candidates;
    for (const cv::KeyPoint& c : cur.keypoints) {
      if ((Eigen::Vector2d(c.pt.x, c.pt.y) - mapped).norm() < 2.0 && std::abs(c.size / (r.size * scale) - 1.0) < 0.3) {
        ++repeated;
        break;
      }
    }
  }
  return candidates > 0 ? static_cast<double>(repeated) / candidates : 0.0;
}

TEST(Surf, DescriptorsAreUnitVectorsOf64Floats) {
  auto surf = make_surf_features();
  const Features f = surf->extract(feature_test_poster());
  ASSERT_GT(f.keypoints.size(), 100U);
  ASSERT_EQ(f.descriptors.cols, 64);
  for (int i = 0; i < f.descriptors.rows; ++i) {
    EXPECT_NEAR(cv::norm(f.descriptors.row(i)), 1.0, 1e-5);
  }
}

TEST(Surf, DetectsRepeatablyUnderScaleAndRotation) {
  auto surf = make_surf_features();
  const Features ref = surf->extract(feature_test_poster());
  const double scale = 0.7;
  // The smallest SURF filter (9 px) has s = 1.2, a 20s = 24 px keypoint: reference keypoints that shrink
  // below 1.3 times that cannot be found at their scale in the smaller view.
  const double min_size = 1.3 * 24.0;
  const auto repeatability_at = [&](double rotation) {
    const Eigen::Matrix3d H = testutil::similarity_about_centre(scale, rotation);
    return repeatability(ref, surf->extract(render_view(feature_test_poster(), H, 640, 480, 1.0, 8)), H, scale, min_size);
  };
  // The paper reports 50–70 % for moderate scale changes; box filters make it fall off with in-plane
  // rotation (their Dxy is not isotropic), as it also shows.
  EXPECT_GT(repeatability_at(0.2), 0.55);  // 0.64 measured
  EXPECT_GT(repeatability_at(0.5), 0.45);  // 0.53 measured
}

TEST(Surf, MatchesAreRotationInvariantAndUprightSurfIsNot) {
  const Eigen::Matrix3d H = testutil::similarity_about_centre(0.9, std::numbers::pi / 4);
  const cv::Mat view = render_view(feature_test_poster(), H, 640, 480, 1.0, 9);
  auto surf = make_surf_features();
  auto upright = make_surf_features(SurfParams{.upright = true});
  int correct = 0;
  EXPECT_GT(testutil::correct_match_fraction(*surf, feature_test_poster(), view, H, &correct), 0.6);
  EXPECT_GT(correct, 50);
  EXPECT_LT(testutil::correct_match_fraction(*upright, feature_test_poster(), view, H, &correct), 0.3);
}

TEST(SurfParams, RejectsOutOfRangeValuesNamingTheKey) {
  EXPECT_THAT([] { SurfParams{.octaves = 0}.validate(); }, ThrowsMessage<ConfigError>(HasSubstr("surf.octaves")));
  EXPECT_THAT([] { SurfParams{.hessian_threshold = -1.0}.validate(); },
              ThrowsMessage<ConfigError>(HasSubstr("surf.hessian_threshold")));
}

}  // namespace
}  // namespace vsnav::vision
