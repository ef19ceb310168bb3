#include "vsnav/laser/obstacle_tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"

namespace {

using vsnav::geometry::Pose2;
using vsnav::laser::ObstacleTracker;
using vsnav::laser::PointGroups;

struct Circle {
  Eigen::Vector2d centre;
  double radius;
};

// The returns a laser at `viewpoint` (robot frame; beams every 0.352° as the thesis's Hokuyo, ±1 cm of noise) gets
// from circles (robot frame), each circle's returns one cluster, nearest hit per beam.
PointGroups scan_circles(const std::vector<Circle>& circles, const Eigen::Vector2d& viewpoint, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<std::vector<Eigen::Vector2d>> hits(circles.size());
  const double step = vsnav::geometry::deg_to_rad(0.352);
  for (double angle = -vsnav::geometry::pi; angle < vsnav::geometry::pi; angle += step) {
    const Eigen::Vector2d u(std::cos(angle), std::sin(angle));
    double nearest = std::numeric_limits<double>::infinity();
    std::size_t which = circles.size();
    for (std::size_t i = 0; i < circles.size(); ++i) {
      const Eigen::Vector2d p = circles[i].centre - viewpoint;
      const double along = p.dot(u);
      const double miss2 = p.squaredNorm() - along * along;
      const double r2 = circles[i].radius * circles[i].radius;
      if (along > 0.0 && miss2 < r2 && along - std::sqrt(r2 - miss2) < nearest) {
        nearest = along - std::sqrt(r2 - miss2);
        which = i;
      }
    }
    if (which < circles.size()) {
      hits[which].push_back(viewpoint + (nearest + noise(rng)) * u);
    }
  }
  PointGroups clusters;
  for (const auto& points : hits) {
    if (!points.empty()) {
      clusters.add_group(points);
    }
  }
  return clusters;
}

// A wall 3 m long at x = 4 (robot frame), as one cluster of returns 2 cm apart.
void add_wall(PointGroups& clusters) {
  for (double y = -1.5; y <= 1.5; y += 0.02) {
    clusters.add_point({4.0, y});
  }
  clusters.close_group();
}

const Eigen::Vector2d kViewpoint(0.15, 0.0);

TEST(ClusterCentre, OfTheReturnsOfARoundBodyIsItsCentre) {
  std::mt19937_64 rng(1);
  for (const double distance : {1.0, 2.0, 4.0}) {
    for (const double radius : {0.2, 0.3}) {
      const Circle body{{distance, 0.3}, radius};
      const PointGroups clusters = scan_circles({body}, kViewpoint, rng);
      ASSERT_EQ(clusters.size(), 1u);
      EXPECT_LT((vsnav::laser::cluster_centre(clusters[0], kViewpoint) - body.centre).norm(), 0.03)
          << distance << " m, radius " << radius;
    }
  }
}

TEST(ObstacleTracker, APersonWalkingIsTrackedMovingWithItsVelocityAndAStillBoxAndAWallAreNot) {
  std::mt19937_64 rng(2);
  ObstacleTracker tracker;
  const Eigen::Vector2d velocity(0.0, 1.1);
  for (int k = 0; k <= 30; ++k) {  // 3 s at 10 Hz, the robot still
    const double t = 0.1 * k;
    PointGroups clusters = scan_circles({{Eigen::Vector2d(3.0, -1.6) + t * velocity, 0.25}, {{2.0, 1.5}, 0.25}},
                                        kViewpoint, rng);
    add_wall(clusters);
    tracker.update(t, clusters, kViewpoint, Pose2{});
    EXPECT_FALSE(tracker.track_of_cluster(clusters.size() - 1).has_value()) << "the wall is tracked at " << t;
  }
  ASSERT_EQ(tracker.tracks().size(), 2u);
  const auto& person = tracker.tracks()[0];
  const auto& still = tracker.tracks()[1];
  EXPECT_TRUE(person.confirmed);
  EXPECT_TRUE(person.moving);
  EXPECT_LT((person.filter.velocity() - velocity).norm(), 0.1);
  EXPECT_LT((person.filter.position() - Eigen::Vector2d(3.0, -1.6 + 3.0 * 1.1)).norm(), 0.05);
  EXPECT_TRUE(still.confirmed);
  EXPECT_FALSE(still.moving);
  EXPECT_LT(still.filter.velocity().norm(), 0.1);
}

TEST(ObstacleTracker, AStillCylinderStaysStaticWhileTheRobotDrivesAndTurns) {
  std::mt19937_64 rng(3);
  ObstacleTracker tracker;
  const Eigen::Vector2d cylinder(3.0, 0.8);  // odometry frame
  Pose2 odom_T_robot;
  for (int k = 0; k <= 60; ++k) {  // 6 s: 0.3 m/s, turning at 0.2 rad/s
    const Eigen::Vector2d in_robot = odom_T_robot.inverse() * cylinder;
    tracker.update(0.1 * k, scan_circles({{in_robot, 0.2}}, kViewpoint, rng), kViewpoint, odom_T_robot);
    ASSERT_EQ(tracker.tracks().size(), 1u) << k;
    EXPECT_FALSE(tracker.tracks()[0].moving) << k;
    odom_T_robot = odom_T_robot * Pose2{0.03, 0.0, 0.02};
  }
  EXPECT_EQ(tracker.tracks()[0].id, 1);
  EXPECT_LT(tracker.tracks()[0].filter.velocity().norm(), 0.1);
}

TEST(ObstacleTracker, TwoPeopleCrossingInTheLasersViewKeepTheirTracks) {
  std::mt19937_64 rng(4);
  ObstacleTracker tracker;
  // Passing each other 2.5 m apart at t = 2 s: the nearer hides the farther for a few scans.
  const auto nearer = [](double t) { return Eigen::Vector2d(2.5, -1.2 + 0.6 * t); };
  const auto farther = [](double t) { return Eigen::Vector2d(5.0, 1.2 - 0.6 * t); };
  int nearer_id = 0;
  int farther_id = 0;
  int hidden_scans = 0;
  for (int k = 0; k <= 40; ++k) {
    const double t = 0.1 * k;
    const PointGroups clusters = scan_circles({{nearer(t), 0.25}, {farther(t), 0.25}}, kViewpoint, rng);
    hidden_scans += clusters.size() < 2 ? 1 : 0;
    tracker.update(t, clusters, kViewpoint, Pose2{});
    if (k == 5) {
      ASSERT_EQ(tracker.tracks().size(), 2u);
      const bool nearer_first = (tracker.tracks()[0].filter.position() - nearer(t)).norm() < 0.2;
      nearer_id = tracker.tracks()[nearer_first ? 0 : 1].id;
      farther_id = tracker.tracks()[nearer_first ? 1 : 0].id;
    }
  }
  EXPECT_GE(hidden_scans, 2);
  const auto track_with = [&](int id) {
    for (const auto& track : tracker.tracks()) {
      if (track.id == id) {
        return &track;
      }
    }
    return static_cast<const vsnav::laser::Track*>(nullptr);
  };
  ASSERT_EQ(tracker.tracks().size(), 2u);
  ASSERT_NE(track_with(nearer_id), nullptr);
  ASSERT_NE(track_with(farther_id), nullptr);
  EXPECT_LT((track_with(nearer_id)->filter.position() - nearer(4.0)).norm(), 0.1);
  EXPECT_LT((track_with(farther_id)->filter.position() - farther(4.0)).norm(), 0.1);
}

TEST(ObstacleTracker, ATrackIsConfirmedAfterItsHitsAndRetiredWhenItsObstacleIsGoneForTheRetireTime) {
  std::mt19937_64 rng(5);
  ObstacleTracker tracker;  // 3 hits confirm, 0.6 s unseen retires
  const Circle body{{2.0, 0.0}, 0.25};
  for (int k = 0; k < 3; ++k) {
    tracker.update(0.1 * k, scan_circles({body}, kViewpoint, rng), kViewpoint, Pose2{});
    ASSERT_EQ(tracker.tracks().size(), 1u);
    EXPECT_EQ(tracker.tracks()[0].confirmed, k == 2) << k;
  }
  const PointGroups nothing;
  tracker.update(0.75, nothing, kViewpoint, Pose2{});  // 0.55 s unseen: kept
  EXPECT_EQ(tracker.tracks().size(), 1u);
  tracker.update(0.9, nothing, kViewpoint, Pose2{});
  EXPECT_TRUE(tracker.tracks().empty());
  tracker.update(1.0, scan_circles({body}, kViewpoint, rng), kViewpoint, Pose2{});
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.tracks()[0].id, 2);  // born again, with an id of its own
  EXPECT_FALSE(tracker.tracks()[0].confirmed);
}

TEST(ObstacleTracker, AssociatesOneClusterWithOneTrackAndGivesTheOtherANewTrack) {
  std::mt19937_64 rng(6);
  ObstacleTracker tracker;
  tracker.update(0.0, scan_circles({{{2.0, 0.0}, 0.2}}, kViewpoint, rng), kViewpoint, Pose2{});
  // Two bodies where there was one, both within the gates.
  tracker.update(0.1, scan_circles({{{2.0, 0.15}, 0.1}, {{2.0, -0.15}, 0.1}}, kViewpoint, rng), kViewpoint, Pose2{});
  ASSERT_EQ(tracker.tracks().size(), 2u);
  EXPECT_EQ(tracker.tracks()[0].hits, 2);
  EXPECT_EQ(tracker.tracks()[1].hits, 1);
  EXPECT_NE(tracker.track_of_cluster(0), tracker.track_of_cluster(1));
}

TEST(ObstacleTracker, BadParametersAreConfigErrorsAndAScanBackInTimeAnInputError) {
  vsnav::laser::TrackingParams params;
  params.confirm_hits = 0;
  try {
    ObstacleTracker{params};
    ADD_FAILURE() << "no ConfigError";
  } catch (const vsnav::ConfigError& error) {
    EXPECT_EQ(error.key_path(), "laser.tracking.confirm_hits");
  }
  ObstacleTracker tracker;
  tracker.update(1.0, PointGroups{}, kViewpoint, Pose2{});
  EXPECT_THROW(tracker.update(0.5, PointGroups{}, kViewpoint, Pose2{}), vsnav::InputError);
}

}  // namespace
