#include "vsnav/geometry/pose2.hpp"

#include <gtest/gtest.h>

#include "support/random.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/se3.hpp"

namespace vsnav::geometry {
namespace {

using vsnav::testutil::Rng;
using vsnav::testutil::uniform;

Pose2 random_pose(Rng& rng) { return {uniform(rng, -10, 10), uniform(rng, -10, 10), uniform(rng, -pi, pi)}; }

void expect_same_pose(const Pose2& a, const Pose2& b, double tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(angle_difference(a.theta, b.theta), 0.0, tolerance);
}

TEST(Pose2, ComposingWithTheInverseGivesIdentity) {
  Rng rng(1);
  for (int i = 0; i < vsnav::testutil::property_cases(); ++i) {
    const Pose2 a = random_pose(rng);
    expect_same_pose(a * a.inverse(), Pose2{}, 1e-12);
    expect_same_pose(a.inverse() * a, Pose2{}, 1e-12);
  }
}

TEST(Pose2, BetweenIsTheRelativePose) {
  Rng rng(2);
  for (int i = 0; i < vsnav::testutil::property_cases(); ++i) {
    const Pose2 world_T_a = random_pose(rng);
    const Pose2 world_T_b = random_pose(rng);
    expect_same_pose(world_T_a * between(world_T_a, world_T_b), world_T_b, 1e-12);
  }
}

TEST(Pose2, CompositionIsAssociativeAndMatchesTheThreeDimensionalMotion) {
  Rng rng(3);
  for (int i = 0; i < vsnav::testutil::property_cases(); ++i) {
    const Pose2 a = random_pose(rng);
    const Pose2 b = random_pose(rng);
    const Pose2 c = random_pose(rng);
    expect_same_pose((a * b) * c, a * (b * c), 1e-11);
    const Eigen::Vector2d p = vsnav::testutil::random_point(rng, 5.0);
    const Eigen::Vector3d expected = to_isometry3(a) * Eigen::Vector3d(p.x(), p.y(), 0.0);
    EXPECT_LT((a * p - expected.head<2>()).norm(), 1e-12);
  }
}

TEST(Pose2, TransformTurnsThenTranslates) {
  const Pose2 world_T_robot{1.0, 2.0, pi / 2.0};
  const Eigen::Vector2d ahead = world_T_robot * Eigen::Vector2d(1.0, 0.0);  // one metre in front
  EXPECT_NEAR(ahead.x(), 1.0, 1e-15);
  EXPECT_NEAR(ahead.y(), 3.0, 1e-15);
}

TEST(Pose2, HeadingStaysWrapped) {
  const Pose2 turned = Pose2{0.0, 0.0, 3.0} * Pose2{0.0, 0.0, 3.0};
  EXPECT_NEAR(turned.theta, 6.0 - 2.0 * pi, 1e-12);
}

}  // namespace
}  // namespace vsnav::geometry
