#include "vsnav/geometry/spherical_camera.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <ostream>

#include "support/random.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::geometry {

// How GoogleTest names the parameter in its output (found by argument-dependent lookup, so not in the
// anonymous namespace).
void PrintTo(SphereFrame frame, std::ostream* out) {
  *out << (frame == SphereFrame::conventional ? "conventional" : "modified");
}

namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using vsnav::testutil::Rng;
using vsnav::testutil::uniform;

class SphericalCameraInFrame : public ::testing::TestWithParam<SphereFrame> {};

TEST_P(SphericalCameraInFrame, CoordinatesRoundTrip) {
  const SphericalCamera camera(GetParam());
  Rng rng(1);
  for (int i = 0; i < vsnav::testutil::property_cases(); ++i) {
    const Eigen::Vector3d point = uniform(rng, 0.1, 10.0) * vsnav::testutil::random_unit_vector(rng);
    const Eigen::Vector3d on_sphere = camera.project(point);
    EXPECT_NEAR(on_sphere.norm(), 1.0, 1e-15);
    const SphericalPoint coords = camera.coordinates(on_sphere);
    EXPECT_GE(coords.theta, 0.0);
    EXPECT_LE(coords.theta, pi);
    EXPECT_LT((camera.sphere_point(coords) - on_sphere).norm(), 1e-12);
    EXPECT_LT((camera.optical_from_sphere(on_sphere) - point.normalized()).norm(), 1e-15);
  }
}

TEST_P(SphericalCameraInFrame, NormalizedImagePointsLandOnTheSphereInFront) {
  const SphericalCamera camera(GetParam());
  const Eigen::Vector2d xy(0.3, -0.2);
  const Eigen::Vector3d expected = Eigen::Vector3d(0.3, -0.2, 1.0) / std::sqrt(0.09 + 0.04 + 1.0);
  EXPECT_LT((camera.optical_from_sphere(camera.project_normalized(xy)) - expected).norm(), 1e-15);
}

TEST_P(SphericalCameraInFrame, CameraCentreHasNoProjection) {
  const SphericalCamera camera(GetParam());
  EXPECT_THAT([&] { camera.project(Eigen::Vector3d::Zero()); }, ThrowsMessage<InputError>(HasSubstr("camera centre")));
}

INSTANTIATE_TEST_SUITE_P(BothFrames, SphericalCameraInFrame,
                         ::testing::Values(SphereFrame::conventional, SphereFrame::modified),
                         [](const ::testing::TestParamInfo<SphereFrame>& frame) {
                           return frame.param == SphereFrame::conventional ? "conventional" : "modified";
                         });

TEST(SphericalCamera, ConventionalFrameMeasuresThetaFromTheOpticalAxis) {
  const SphericalCamera camera(SphereFrame::conventional);
  EXPECT_NEAR(camera.coordinates(camera.project({0.0, 0.0, 2.0})).theta, 0.0, 1e-15);
  // A point behind the camera is still represented, with θ > π/2 (the perspective image cannot).
  EXPECT_GT(camera.coordinates(camera.project({0.1, 0.0, -2.0})).theta, pi / 2.0);
  EXPECT_NEAR(camera.coordinates(camera.project({0.0, 1.0, 1.0})).phi, pi / 2.0, 1e-15);  // below: +y
}

TEST(SphericalCamera, ModifiedFrameHasXForwardYLeftZUp) {
  const SphericalCamera camera(SphereFrame::modified);
  EXPECT_LT((camera.project({0.0, 0.0, 3.0}) - Eigen::Vector3d::UnitX()).norm(), 1e-15);  // optical axis
  EXPECT_LT((camera.project({-1.0, 0.0, 0.0}) - Eigen::Vector3d::UnitY()).norm(), 1e-15);  // left
  EXPECT_LT((camera.project({0.0, -1.0, 0.0}) - Eigen::Vector3d::UnitZ()).norm(), 1e-15);  // up
  const SphericalPoint ahead = camera.coordinates(camera.project({0.0, 0.0, 1.0}));
  EXPECT_NEAR(ahead.theta, pi / 2.0, 1e-15);
  EXPECT_NEAR(ahead.phi, 0.0, 1e-15);
  // A point to the left at eye level: same latitude, positive azimuth.
  const SphericalPoint left = camera.coordinates(camera.project({-1.0, 0.0, 1.0}));
  EXPECT_NEAR(left.theta, pi / 2.0, 1e-15);
  EXPECT_NEAR(left.phi, pi / 4.0, 1e-15);
}

}  // namespace
}  // namespace vsnav::geometry
