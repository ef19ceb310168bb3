#include "vsnav/geometry/pinhole_camera.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/random.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::geometry {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using vsnav::testutil::Rng;
using vsnav::testutil::uniform;

PinholeCamera skewed_camera() { return PinholeCamera({550.0, 540.0, 321.0, 239.0, 0.8}, 640, 480); }

TEST(PinholeCamera, PixelAndNormalizedCoordinatesRoundTrip) {
  const PinholeCamera camera = skewed_camera();
  EXPECT_LT((camera.K() * camera.K_inverse() - Eigen::Matrix3d::Identity()).norm(), 1e-12);  // entries ~500
  Rng rng(1);
  for (int i = 0; i < vsnav::testutil::property_cases(); ++i) {
    const Eigen::Vector2d pixel(uniform(rng, -100, 740), uniform(rng, -100, 580));
    EXPECT_LT((camera.pixel_from_normalized(camera.normalized_from_pixel(pixel)) - pixel).norm(), 1e-10);
    const Eigen::Vector3d expected = camera.K_inverse() * pixel.homogeneous();
    EXPECT_LT((camera.unproject(pixel) - expected).norm(), 1e-12);
  }
}

TEST(PinholeCamera, ProjectThenUnprojectRecoversThePointAtItsDepth) {
  const PinholeCamera camera = skewed_camera();
  Rng rng(2);
  for (int i = 0; i < vsnav::testutil::property_cases(); ++i) {
    const Eigen::Vector3d point(uniform(rng, -3, 3), uniform(rng, -2, 2), uniform(rng, 0.1, 20));
    const auto pixel = camera.project(point);
    ASSERT_TRUE(pixel.has_value());
    EXPECT_LT((point.z() * camera.unproject(*pixel) - point).norm(), 1e-9);
  }
}

TEST(PinholeCamera, PointBehindTheCameraIsNotVisible) {
  const PinholeCamera camera = PinholeCamera::from_horizontal_fov(640, 480, deg_to_rad(60.0));
  EXPECT_FALSE(camera.project(Eigen::Vector3d(0.0, 0.0, -1.0)).has_value());
  EXPECT_FALSE(camera.is_visible(Eigen::Vector3d(0.0, 0.0, -1.0)));
  EXPECT_FALSE(camera.is_visible(Eigen::Vector3d(0.0, 0.0, 0.0)));
  EXPECT_TRUE(camera.is_visible(Eigen::Vector3d(0.0, 0.0, 1.0)));
}

TEST(PinholeCamera, HorizontalFieldOfViewReachesTheImageBorders) {
  const double hfov = deg_to_rad(60.0);
  const PinholeCamera camera = PinholeCamera::from_horizontal_fov(640, 480, hfov);
  const double edge = std::tan(hfov / 2.0);
  // The borders of the outer pixels, at −½ and width − ½.
  EXPECT_NEAR(camera.pixel_from_normalized({edge, 0.0}).x(), 639.5, 1e-9);
  EXPECT_NEAR(camera.pixel_from_normalized({-edge, 0.0}).x(), -0.5, 1e-9);
  EXPECT_TRUE(camera.is_visible(Eigen::Vector3d(edge * 0.999, 0.0, 1.0)));
  EXPECT_FALSE(camera.is_visible(Eigen::Vector3d(edge * 1.001, 0.0, 1.0)));
  EXPECT_FALSE(camera.is_visible(Eigen::Vector3d(edge * 0.999, 0.0, 1.0), 5.0));
}

TEST(PinholeCamera, BadIntrinsicsAreInputErrors) {
  EXPECT_THAT([] { PinholeCamera({0.0, 500.0, 320.0, 240.0}, 640, 480); },
              ThrowsMessage<InputError>(HasSubstr("focal lengths must be > 0")));
  EXPECT_THAT([] { PinholeCamera({500.0, 500.0, 320.0, 240.0}, 0, 480); },
              ThrowsMessage<InputError>(HasSubstr("image size")));
  EXPECT_THAT([] { PinholeCamera({500.0, std::nan(""), 320.0, 240.0}, 640, 480); },
              ThrowsMessage<InputError>(HasSubstr("non-finite")));
  EXPECT_THAT([] { PinholeCamera::from_horizontal_fov(640, 480, deg_to_rad(190.0)); },
              ThrowsMessage<InputError>(HasSubstr("field of view")));
}

}  // namespace
}  // namespace vsnav::geometry
