#include "vsnav/control/symmetric_features.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "support/random.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/se3.hpp"

namespace vsnav::control {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

struct PlanarTarget {
  Eigen::Vector3d normal;  // in the desired camera frame
  double distance;
  std::vector<Eigen::Vector3d> desired_points;
};

// Four random points of a random plane in front of the desired camera, seen within ±40° of its axis.
PlanarTarget random_target(testutil::Rng& rng) {
  PlanarTarget target;
  target.normal = (Eigen::Vector3d::UnitZ() + 0.2 * testutil::random_unit_vector(rng)).normalized();
  target.distance = testutil::uniform(rng, 1.0, 5.0);
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d ray(testutil::uniform(rng, -0.7, 0.7), testutil::uniform(rng, -0.7, 0.7), 1.0);
    target.desired_points.push_back(ray * target.distance / target.normal.dot(ray));
  }
  return target;
}

SphericalServoInput observe(const PlanarTarget& target, const Eigen::Isometry3d& desired_T_current) {
  SphericalServoInput input;
  input.desired_T_current = desired_T_current;
  for (const Eigen::Vector3d& P : target.desired_points) {
    const Eigen::Vector3d current = desired_T_current.inverse() * P;
    input.desired_bearings.push_back(P.normalized());
    input.desired_distances.push_back(P.norm());
    input.current_bearings.push_back(current.normalized());
    input.current_distances.push_back(current.norm());
  }
  return input;
}

TEST(SymmetricVirtualFeatures, AreTheCurrentViewOfASquareOfTheTargetPlaneCentredOnTheDesiredAxis) {
  testutil::Rng rng(91);
  for (int i = 0; i < testutil::property_cases(200); ++i) {
    SCOPED_TRACE(i);
    const PlanarTarget target = random_target(rng);
    // Any pose, the target behind the current camera included: the sphere keeps every point.
    const Eigen::Isometry3d desired_T_current = geometry::make_isometry(
        testutil::random_rotation(rng), {testutil::uniform(rng, -2, 2), testutil::uniform(rng, -2, 2),
                                         testutil::uniform(rng, -3, 0.5)});
    const SymmetricVirtualTarget virtual_target = symmetric_virtual_target(observe(target, desired_T_current));
    const SphericalServoInput& points = virtual_target.points;
    ASSERT_EQ(points.current_bearings.size(), 4u);
    std::vector<Eigen::Vector2d> images;
    for (std::size_t k = 0; k < 4; ++k) {
      const Eigen::Vector3d desired = points.desired_distances[k] * points.desired_bearings[k];
      // On the target's plane, in front of the desired camera.
      EXPECT_NEAR(target.normal.dot(desired), target.distance, 1e-9);
      images.push_back(desired.head<2>() / desired.z());
      // The current point is the same plane point seen from the current camera (H X* = X on the plane).
      const Eigen::Vector3d current = points.current_distances[k] * points.current_bearings[k];
      EXPECT_LT((current - desired_T_current.inverse() * desired).norm(), 1e-9);
    }
    // A square centred on the desired optical axis: symmetric about both image axes.
    EXPECT_LT((images[0] + images[2]).norm(), 1e-12);
    EXPECT_LT((images[1] + images[3]).norm(), 1e-12);
    EXPECT_NEAR(images[0].x(), images[0].y(), 1e-12);
    EXPECT_NEAR(images[1].x(), -images[1].y(), 1e-12);
    EXPECT_GT(images[0].x(), 0.0);
    // The centre is the plane's point on the desired optical axis.
    const Eigen::Vector3d centre = desired_T_current * virtual_target.current_centre;
    EXPECT_LT(centre.head<2>().norm(), 1e-9);
    EXPECT_NEAR(target.normal.dot(centre), target.distance, 1e-9);
  }
}

TEST(SymmetricVirtualFeatures, SquareHasTheSizeOfTheTargetsImage) {
  // A 2 m × 1 m target 2 m away spans 1 × 0.5 in normalized units: the square's half side is (1 + 0.5)/4.
  PlanarTarget target{Eigen::Vector3d::UnitZ(), 2.0, {{1.0, 0.5, 2.0}, {-1.0, 0.5, 2.0}, {-1.0, -0.5, 2.0}, {1.0, -0.5, 2.0}}};
  const SphericalServoInput points = symmetric_virtual_input(observe(target, Eigen::Isometry3d::Identity()));
  const Eigen::Vector3d first = points.desired_bearings[0];
  EXPECT_NEAR(first.x() / first.z(), 0.375, 1e-12);
  EXPECT_NEAR(first.y() / first.z(), 0.375, 1e-12);
}

TEST(SymmetricVirtualFeatures, CollinearOrMissingPointsAreRejected) {
  PlanarTarget line{Eigen::Vector3d::UnitZ(), 2.0, {{0.0, 0.0, 2.0}, {1.0, 0.0, 2.0}, {2.0, 0.0, 2.0}}};
  EXPECT_THAT([&] { symmetric_virtual_input(observe(line, Eigen::Isometry3d::Identity())); },
              ThrowsMessage<InputError>(HasSubstr("collinear")));
  SphericalServoInput input = observe(line, Eigen::Isometry3d::Identity());
  input.desired_distances.clear();
  EXPECT_THAT([&] { symmetric_virtual_input(input); }, ThrowsMessage<InputError>(HasSubstr("0 desired distances")));
}

}  // namespace
}  // namespace vsnav::control
