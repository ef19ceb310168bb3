#include "vsnav_ros/static_transforms.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

namespace vsnav::ros_adapter {
namespace {

Eigen::Isometry3d pose(double x, double y, double z, double yaw, double pitch) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(x, y, z);
  return t;
}

// REP-103's optical frame (z forward, x right, y down) in a body frame (x forward, y left, z up).
Eigen::Isometry3d optical() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return t;
}

void expect_isometry_near(const Eigen::Isometry3d& actual, const Eigen::Isometry3d& expected) {
  EXPECT_LT((actual.matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-12) << actual.matrix() << "\n\n"
                                                                               << expected.matrix();
}

TEST(StaticTransforms, ComposesATwoLinkChainFromTheBaseToTheCameraOpticalFrame) {
  // A camera on a bracket: base_link → camera_link (0.1 m ahead, 0.9 m up, tilted 0.2 rad down) → camera_optical.
  const Eigen::Isometry3d base_T_link = pose(0.1, 0.0, 0.9, 0.0, 0.2);
  StaticTransforms transforms;
  transforms.set("camera_link", "camera_optical", optical());
  transforms.set("base_link", "camera_link", base_T_link);
  const std::optional<Eigen::Isometry3d> base_T_optical = transforms.lookup("base_link", "camera_optical");
  ASSERT_TRUE(base_T_optical);
  expect_isometry_near(*base_T_optical, base_T_link * optical());
  // And back: the inverse.
  const std::optional<Eigen::Isometry3d> optical_T_base = transforms.lookup("camera_optical", "base_link");
  ASSERT_TRUE(optical_T_base);
  expect_isometry_near(*optical_T_base, (base_T_link * optical()).inverse());
  EXPECT_EQ(transforms.chain("camera_optical"), "'camera_optical' ← 'camera_link' ← 'base_link'");
}

TEST(StaticTransforms, GoesThroughTheNearestCommonAncestorOfSiblings) {
  // A laser on base_footprint beside base_link: base_link → laser is footprint_T_base⁻¹ · footprint_T_laser.
  const Eigen::Isometry3d footprint_T_base = pose(0.0, 0.0, 0.05, 0.0, 0.0);
  const Eigen::Isometry3d footprint_T_laser = pose(0.2, -0.05, 0.3, 0.1, 0.0);
  StaticTransforms transforms;
  transforms.set("base_footprint", "base_link", footprint_T_base);
  transforms.set("base_footprint", "laser", footprint_T_laser);
  const std::optional<Eigen::Isometry3d> base_T_laser = transforms.lookup("base_link", "laser");
  ASSERT_TRUE(base_T_laser);
  expect_isometry_near(*base_T_laser, footprint_T_base.inverse() * footprint_T_laser);
}

// (tests/support/random.hpp needs C++20, these tests are C++17 like the code: a seeded engine of their own.)
TEST(StaticTransforms, AnyChainComposesToTheProductOfItsLinks) {
  std::mt19937_64 rng(11);
  const auto uniform = [&rng](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  for (int trial = 0; trial < 200; ++trial) {
    const int links = std::uniform_int_distribution<int>(1, 6)(rng);
    StaticTransforms transforms;
    Eigen::Isometry3d root_T_leaf = Eigen::Isometry3d::Identity();
    for (int i = 0; i < links; ++i) {
      const Eigen::Isometry3d link =
          pose(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-3, 3), uniform(-1.5, 1.5));
      transforms.set("f" + std::to_string(i), "f" + std::to_string(i + 1), link);
      root_T_leaf = root_T_leaf * link;
    }
    const std::optional<Eigen::Isometry3d> found = transforms.lookup("f0", "f" + std::to_string(links));
    ASSERT_TRUE(found) << "trial " << trial;
    expect_isometry_near(*found, root_T_leaf);
  }
}

TEST(StaticTransforms, FindsNothingBetweenTwoTreesOrInALoopAndTheIdentityForOneFrame) {
  StaticTransforms transforms;
  transforms.set("base_link", "camera_optical", optical());
  transforms.set("other_robot", "laser", pose(0.2, 0, 0.3, 0, 0));
  EXPECT_FALSE(transforms.lookup("base_link", "laser"));
  EXPECT_FALSE(transforms.lookup("base_link", "unknown"));
  expect_isometry_near(*transforms.lookup("base_link", "base_link"), Eigen::Isometry3d::Identity());

  StaticTransforms loop;
  loop.set("a", "b", pose(1, 0, 0, 0, 0));
  loop.set("b", "a", pose(1, 0, 0, 0, 0));
  EXPECT_FALSE(loop.lookup("base_link", "a"));
  EXPECT_EQ(loop.chain("a"), "'a' ← 'b' ← 'a'");
}

TEST(StaticTransforms, KeepsTheLatestTransformOfAChild) {
  StaticTransforms transforms;
  transforms.set("base_link", "laser", pose(0.2, 0, 0.3, 0, 0));
  transforms.set("base_link", "laser", pose(0.1, 0, 0.3, 0, 0));
  EXPECT_NEAR(transforms.lookup("base_link", "laser")->translation().x(), 0.1, 1e-15);
}

}  // namespace
}  // namespace vsnav::ros_adapter
