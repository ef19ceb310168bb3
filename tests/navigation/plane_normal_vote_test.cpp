#include "vsnav/navigation/plane_normal_vote.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::navigation {
namespace {

const Eigen::Vector3d kLevelCameraUp{0.0, -1.0, 0.0};  // a level camera's vertical (y down)

// A level plane normal at `yaw` [rad] from the optical axis, facing the camera.
Eigen::Vector3d level_wall_normal(double yaw) { return {std::sin(yaw), 0.0, std::cos(yaw)}; }

double angle_between_normals(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// The decompositions of the homography from the goal camera to a level camera at `position` (goal frame, x right,
// z forward) turned by `yaw` about the vertical, of the plane with normal n at distance d, each entry of H off by
// Gaussian noise of `noise`.
std::vector<geometry::HomographyDecomposition> decomposed_view(const Eigen::Vector3d& position, double yaw,
                                                    const Eigen::Vector3d& n, double d, double noise,
                                                    std::mt19937& rng) {
  const Eigen::Matrix3d goal_R_cur = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d R = goal_R_cur.transpose();  // X_cur = R X_goal + t
  const Eigen::Vector3d t = -R * position;
  Eigen::Matrix3d H = R + t * n.transpose() / d;
  std::normal_distribution<double> gauss(0.0, noise);
  for (int i = 0; i < 9; ++i) {
    H(i / 3, i % 3) += gauss(rng);
  }
  const std::vector<Eigen::Vector2d> poster{{-0.1, -0.13}, {0.1, -0.13}, {0.1, 0.13}, {-0.1, 0.13}};
  return geometry::decompose_homography(H, poster);
}

TEST(PlaneNormalVote, FindsTheNormalEveryViewAgreesOnFromRandomViewsAroundTheGoal) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> tilt(-geometry::deg_to_rad(30.0), geometry::deg_to_rad(30.0));
  std::uniform_real_distribution<double> side(-1.5, 1.5);
  std::uniform_real_distribution<double> back(-4.0, -0.5);
  std::uniform_real_distribution<double> glance(-geometry::deg_to_rad(15.0), geometry::deg_to_rad(15.0));
  for (int scene = 0; scene < 30; ++scene) {
    const Eigen::Vector3d n = level_wall_normal(tilt(rng));
    const double d = 2.5;
    PlaneNormalVote vote(kLevelCameraUp);
    for (int k = 0; k < 40; ++k) {
      const Eigen::Vector3d position{side(rng), 0.0, back(rng)};
      // Looking at the poster's centre (on the optical axis at d), give or take a glance.
      const double yaw = std::atan2(-position.x(), d - position.z()) + glance(rng);
      const auto solutions = decomposed_view(position, yaw, n, d, 0.002, rng);
      ASSERT_FALSE(solutions.empty());
      const double ratio = solutions.front().t_over_d.norm();
      vote.add(solutions, std::pow(ratio / (1.0 + ratio), 2));
    }
    ASSERT_TRUE(vote.normal().has_value());
    EXPECT_LT(geometry::rad_to_deg(angle_between_normals(*vote.normal(), n)), 1.0) << "scene " << scene;
    EXPECT_NEAR(vote.normal()->norm(), 1.0, 1e-12);
    EXPECT_NEAR(vote.normal()->y(), 0.0, 1e-12);
  }
}

TEST(PlaneNormalVote, NothingBeforeTheFirstVoteAndNormalsThatAreNotLevelAreLeftOut) {
  PlaneNormalVote vote(kLevelCameraUp);
  EXPECT_FALSE(vote.normal().has_value());
  geometry::HomographyDecomposition floor_like;
  floor_like.n = Eigen::Vector3d(0.0, -0.9, 0.43).normalized();  // a plane seen from above: not a wall
  vote.add(std::vector{floor_like}, 1.0);
  EXPECT_FALSE(vote.normal().has_value());
  geometry::HomographyDecomposition wall;
  wall.n = level_wall_normal(geometry::deg_to_rad(10.0));
  vote.add(std::vector{wall}, 1.0);
  ASSERT_TRUE(vote.normal().has_value());
  EXPECT_LT(geometry::rad_to_deg(angle_between_normals(*vote.normal(), wall.n)), 0.01);
}

TEST(PlaneNormalVote, TwoEquallyVotedNormalsGoToTheOneNearerTheOpticalAxis) {
  PlaneNormalVote vote(kLevelCameraUp);
  geometry::HomographyDecomposition frontal;
  frontal.n = level_wall_normal(geometry::deg_to_rad(5.0));
  geometry::HomographyDecomposition oblique;
  oblique.n = level_wall_normal(geometry::deg_to_rad(-35.0));
  for (int k = 0; k < 10; ++k) {
    vote.add(std::vector{frontal, oblique}, 1.0);
  }
  ASSERT_TRUE(vote.normal().has_value());
  EXPECT_LT(geometry::rad_to_deg(angle_between_normals(*vote.normal(), frontal.n)), 0.01);
}

TEST(PlaneNormalVote, RefusesAVerticalThatIsZeroOrTheOpticalAxis) {
  EXPECT_THROW(PlaneNormalVote{Eigen::Vector3d::Zero()}, InputError);
  EXPECT_THROW(PlaneNormalVote{Eigen::Vector3d::UnitZ()}, InputError);
}

}  // namespace
}  // namespace vsnav::navigation
