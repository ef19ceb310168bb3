#include "vsnav/geometry/pose2.hpp"

#include <gtest/gtest.h>

#include <cmath>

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

TEST(UnicycleMotion, DrivesStraightWithoutTurning) {
  const auto pose = unicycle_motion({1.0, 2.0, pi / 3.0}, 0.5, 0.0, 2.0);
  EXPECT_NEAR(pose.x, 1.0 + std::cos(pi / 3.0), 1e-12);
  EXPECT_NEAR(pose.y, 2.0 + std::sin(pi / 3.0), 1e-12);
  EXPECT_NEAR(pose.theta, pi / 3.0, 1e-12);
}

TEST(UnicycleMotion, FollowsTheCircleOfRadiusVOverOmega) {
  // υ = 0.2, ω = 0.4: radius 0.5 about (0, 0.5) from the origin facing +x.
  for (const double t : {0.5, 1.0, 3.0, 2.0 * pi / 0.4}) {
    const auto pose = unicycle_motion({}, 0.2, 0.4, t);
    EXPECT_NEAR((Eigen::Vector2d(pose.x, pose.y) - Eigen::Vector2d(0.0, 0.5)).norm(), 0.5, 1e-12);
    EXPECT_NEAR(angle_difference(pose.theta, 0.4 * t), 0.0, 1e-12);
  }
}

TEST(UnicycleMotion, MatchesFineEulerStepsForTinyTurnRates) {
  const auto exact = unicycle_motion({}, 0.3, 1e-7, 10.0);
  Pose2 euler;
  for (int k = 0; k < 100000; ++k) {
    euler = {euler.x + 0.3 * 1e-4 * std::cos(euler.theta), euler.y + 0.3 * 1e-4 * std::sin(euler.theta),
             euler.theta + 1e-7 * 1e-4};
  }
  EXPECT_NEAR(exact.x, euler.x, 1e-9);
  EXPECT_NEAR(exact.y, euler.y, 1e-9);
}

TEST(UnicycleMotion, GoingBackInTimeUndoesTheStep) {
  Rng rng(5);
  for (int i = 0; i < testutil::property_cases(200); ++i) {
    const Pose2 start{uniform(rng, -5.0, 5.0), uniform(rng, -5.0, 5.0), uniform(rng, -pi, pi)};
    const double v = uniform(rng, -1.0, 1.0);
    const double omega = uniform(rng, -3.0, 3.0);
    const double dt = uniform(rng, 0.0, 2.0);
    const Pose2 back = unicycle_motion(unicycle_motion(start, v, omega, dt), v, omega, -dt);
    EXPECT_NEAR(back.x, start.x, 1e-12);
    EXPECT_NEAR(back.y, start.y, 1e-12);
    EXPECT_NEAR(angle_difference(back.theta, start.theta), 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace vsnav::geometry
