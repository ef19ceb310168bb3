#include "vsnav/vision/stereo_rig.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "support/random.hpp"
#include "vsnav/error.hpp"

namespace vsnav::vision {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using testutil::Rng;
using testutil::uniform;

geometry::PinholeCamera camera_500() { return geometry::PinholeCamera({500.0, 500.0, 320.0, 240.0, 0.0}, 640, 480); }

TEST(StereoRig, TriangulatesWithTheThesisFormula) {
  const StereoRig rig(camera_500(), 0.1);
  // d = 420 − 400 = 20 px: X = 0.1·100/20, Y = 0.1·60/20, Z = 500·0.1/20 (eq. B.36).
  const auto point = rig.triangulate({420.0, 300.0}, {400.0, 300.0});
  ASSERT_TRUE(point.has_value());
  EXPECT_NEAR(point->x(), 0.5, 1e-12);
  EXPECT_NEAR(point->y(), 0.3, 1e-12);
  EXPECT_NEAR(point->z(), 2.5, 1e-12);
}

TEST(StereoRig, TriangulationInvertsProjectionIntoBothImages) {
  const StereoRig rig(geometry::PinholeCamera({520.0, 480.0, 300.0, 250.0, 0.0}, 640, 480), 0.12);
  Rng rng(3);
  for (int i = 0; i < testutil::property_cases(1000); ++i) {
    const Eigen::Vector3d point(uniform(rng, -4.0, 4.0), uniform(rng, -2.0, 2.0), uniform(rng, 0.3, 30.0));
    const auto left = rig.project_left(point);
    const auto right = rig.project_right(point);
    ASSERT_TRUE(left && right);
    EXPECT_NEAR(left->y(), right->y(), 1e-9) << "a rectified pair sees a point on one row";
    EXPECT_NEAR(left->x() - right->x(), rig.disparity_at(point.z()), 1e-9);
    const auto back = rig.triangulate(*left, *right);
    ASSERT_TRUE(back.has_value());
    EXPECT_LT((*back - point).norm(), 1e-9 * point.norm());
  }
}

TEST(StereoRig, TheRightCameraSitsBaselineToTheRight) {
  const StereoRig rig(camera_500(), 0.2);
  // A point straight ahead of the right camera projects onto the right image's principal point.
  const auto right = rig.project_right({0.2, 0.0, 3.0});
  ASSERT_TRUE(right.has_value());
  EXPECT_NEAR(right->x(), 320.0, 1e-12);
  EXPECT_NEAR(rig.depth_at(rig.disparity_at(3.0)), 3.0, 1e-12);
}

TEST(StereoRig, GivesNoPointForANonPositiveDisparity) {
  const StereoRig rig(camera_500(), 0.1);
  EXPECT_FALSE(rig.triangulate({400.0, 200.0}, {400.0, 200.0}).has_value());
  EXPECT_FALSE(rig.triangulate({400.0, 200.0}, {410.0, 200.0}).has_value());
  EXPECT_FALSE(rig.project_left({0.0, 0.0, -1.0}).has_value());
  EXPECT_FALSE(rig.project_right({0.0, 0.0, 0.0}).has_value());
}

TEST(StereoRig, RejectsABadBaselineOrASkewedCamera) {
  EXPECT_THAT([] { StereoRig(camera_500(), 0.0); }, ThrowsMessage<InputError>(HasSubstr("baseline")));
  EXPECT_THAT([] { StereoRig(camera_500(), std::nan("")); }, ThrowsMessage<InputError>(HasSubstr("baseline")));
  EXPECT_THAT([] { StereoRig(geometry::PinholeCamera({500.0, 500.0, 320.0, 240.0, 1.0}, 640, 480), 0.1); },
              ThrowsMessage<InputError>(HasSubstr("skew")));
}

}  // namespace
}  // namespace vsnav::vision
