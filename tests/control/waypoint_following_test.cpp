#include "vsnav/control/waypoint_following.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/polyline.hpp"

namespace vsnav::control {
namespace {

using geometry::Pose2;

constexpr double kPeriod = 1.0 / 15.0;  // [s] one command per camera frame, as the teach drive runs

struct Drive {
  Pose2 end;
  std::vector<Eigen::Vector2d> positions;
  double duration_s = 0.0;
  bool finished = false;
};

// The follower in closed loop on an exact unicycle, for at most `max_s` seconds.
Drive drive(std::vector<Waypoint> waypoints, const Pose2& start, double max_s = 200.0) {
  WaypointFollower follower(std::move(waypoints));
  Drive result;
  Pose2 pose = start;
  for (double t = 0.0; t < max_s && !follower.finished(); t += kPeriod) {
    pose = geometry::integrate_unicycle(pose, follower.command(pose), kPeriod);
    result.positions.push_back(pose.translation());
    result.duration_s = t + kPeriod;
  }
  result.end = pose;
  result.finished = follower.finished();
  return result;
}

// The largest distance from a driven position to the polyline through the waypoints.
double largest_deviation(const std::vector<Eigen::Vector2d>& driven, const std::vector<Eigen::Vector2d>& path) {
  double largest = 0.0;
  for (const Eigen::Vector2d& p : driven) {
    double nearest = INFINITY;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      nearest = std::min(nearest, geometry::point_segment_distance(p, path[i], path[i + 1]));
    }
    largest = std::max(largest, nearest);
  }
  return largest;
}

TEST(WaypointFollowing, DrivesAnLShapedPathToItsEndAndTurnsToTheEndHeading) {
  const Drive result = drive({{{0.0, 0.0}, {}}, {{3.0, 0.0}, {}}, {{3.0, 2.0}, geometry::deg_to_rad(180.0)}}, {});
  ASSERT_TRUE(result.finished);
  EXPECT_LT((result.end.translation() - Eigen::Vector2d(3.0, 2.0)).norm(), 0.02);
  EXPECT_NEAR(geometry::angle_difference(result.end.theta, M_PI), 0.0, 0.005);
  // The corner is cut by at most what the look-ahead and the corner radius allow.
  EXPECT_LT(largest_deviation(result.positions, {{0.0, 0.0}, {3.0, 0.0}, {3.0, 2.0}}), 0.15);
}

TEST(WaypointFollowing, APathThatTurnsBackIsDrivenToItsTurnBeforeComingBack) {
  const Drive result =
      drive({{{0.0, 0.0}, {}}, {{4.0, 0.2}, geometry::deg_to_rad(0.0)}, {{0.5, -0.5}, geometry::deg_to_rad(180.0)}},
            {0.0, 0.0, 0.05});
  ASSERT_TRUE(result.finished);
  double farthest = 0.0;
  for (const Eigen::Vector2d& p : result.positions) {
    farthest = std::max(farthest, p.x());
  }
  EXPECT_NEAR(farthest, 4.0, 0.03);
  EXPECT_LT((result.end.translation() - Eigen::Vector2d(0.5, -0.5)).norm(), 0.02);
  EXPECT_NEAR(geometry::angle_difference(result.end.theta, M_PI), 0.0, 0.005);
}

TEST(WaypointFollowing, FromRandomStartHeadingsReachesTheEndOfRandomPaths) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coordinate(-4.0, 4.0);
  std::uniform_real_distribution<double> heading(-M_PI, M_PI);
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<Waypoint> path{{{0.0, 0.0}, {}}};
    for (int i = 0; i < 4; ++i) {
      path.push_back(
          {{coordinate(rng), coordinate(rng)}, i % 2 == 1 ? std::optional<double>(heading(rng)) : std::nullopt});
    }
    const Drive result = drive(path, {0.0, 0.0, heading(rng)});
    ASSERT_TRUE(result.finished) << "trial " << trial;
    EXPECT_LT((result.end.translation() - path.back().position).norm(), 0.02) << "trial " << trial;
  }
}

TEST(WaypointFollowing, NeverExceedsItsSpeedAndTurnRate) {
  WaypointFollower follower({{{0.0, 0.0}, {}}, {{2.0, 1.0}, {}}, {{0.0, 2.0}, 1.0}});
  Pose2 pose{0.0, 0.0, 2.0};
  for (int i = 0; i < 3000 && !follower.finished(); ++i) {
    const geometry::UnicycleVelocity command = follower.command(pose);
    EXPECT_GE(command.linear, 0.0);
    EXPECT_LE(command.linear, WaypointFollowingParams{}.speed + 1e-12);
    EXPECT_LE(std::abs(command.angular), WaypointFollowingParams{}.max_turn_rate + 1e-12);
    pose = geometry::integrate_unicycle(pose, command, kPeriod);
  }
  EXPECT_TRUE(follower.finished());
}

TEST(WaypointFollowing, RefusesTooFewOrNonFiniteWaypointsAndBadParameters) {
  EXPECT_THROW(WaypointFollower({{{0.0, 0.0}, {}}}), InputError);
  EXPECT_THROW(WaypointFollower({{{0.0, 0.0}, {}}, {{NAN, 1.0}, {}}}), InputError);
  EXPECT_THROW(WaypointFollower({{{0.0, 0.0}, {}}, {{1.0, 1.0}, INFINITY}}), InputError);
  WaypointFollowingParams params;
  params.lookahead = 0.0;
  try {
    WaypointFollower({{{0.0, 0.0}, {}}, {{1.0, 1.0}, {}}}, params);
    FAIL() << "a look-ahead of 0 must be refused";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "waypoint_following.lookahead");
  }
}

}  // namespace
}  // namespace vsnav::control
