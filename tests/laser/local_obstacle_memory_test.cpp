#include "vsnav/laser/local_obstacle_memory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "scan_scenes.hpp"
#include "vsnav/error.hpp"

namespace {

using vsnav::geometry::Pose2;
using vsnav::laser::LaserScan;
using vsnav::laser::LocalObstacleMemory;
using vsnav::laser::LocalObstacleMemoryParams;
using vsnav::testutil::Scene;

// One scan of `world` from `odom_T_laser` at `stamp`, given to `memory` with its points.
void observe(LocalObstacleMemory& memory, const Scene& world, const Pose2& odom_T_laser, double stamp) {
  LaserScan scan = vsnav::testutil::cast_scan(vsnav::testutil::seen_from(world, odom_T_laser));
  scan.stamp = stamp;
  std::vector<Eigen::Vector2d> points;
  for (const auto& point : vsnav::laser::valid_points(scan, odom_T_laser)) {
    points.push_back(point.position);
  }
  memory.update(scan, odom_T_laser, points);
}

// How many remembered points lie within `radius` of `centre`.
std::size_t points_near(const LocalObstacleMemory& memory, const Eigen::Vector2d& centre, double radius) {
  std::size_t count = 0;
  for (const auto& point : memory.points()) {
    count += (point.position - centre).norm() <= radius ? 1 : 0;
  }
  return count;
}

// Whether every point of the segment a–b has a remembered point within `gap` [m].
bool covers(const LocalObstacleMemory& memory, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double gap) {
  const int samples = static_cast<int>(std::ceil((b - a).norm() / (0.5 * gap)));
  for (int i = 0; i <= samples; ++i) {
    const Eigen::Vector2d sample = a + (b - a) * (static_cast<double>(i) / samples);
    if (points_near(memory, sample, gap) == 0) {
      return false;
    }
  }
  return true;
}

// A wall 1 m ahead of the start, across the robot's way, 2 m long.
Scene wall_ahead() { return Scene().polyline({{1.0, -1.0}, {1.0, 1.0}}); }

// The robot at the origin turned round: the wall is straight behind, in the 120° the laser does not cover.
const Pose2 kTurnedRound{0.0, 0.0, std::numbers::pi};

TEST(LocalObstacleMemory, RemembersAWallThatHasGoneIntoTheBlindSector) {
  LocalObstacleMemory memory;
  observe(memory, wall_ahead(), Pose2{}, 0.0);
  ASSERT_TRUE(covers(memory, {1.0, -1.0}, {1.0, 1.0}, 0.1));
  observe(memory, wall_ahead(), kTurnedRound, 1.0);  // sees nothing
  EXPECT_TRUE(covers(memory, {1.0, -1.0}, {1.0, 1.0}, 0.1));  // no gap of more than 10 cm
  for (const auto& point : memory.points()) {
    EXPECT_NEAR(point.position.x(), 1.0, 1e-9);
    EXPECT_DOUBLE_EQ(point.stamp, 0.0);
  }
}

TEST(LocalObstacleMemory, ForgetsWhatANewerScanSeesThrough) {
  LocalObstacleMemory memory;
  const Scene far_wall = Scene().polyline({{2.0, -2.0}, {2.0, 2.0}});
  observe(memory, Scene(far_wall).circle({1.0, 0.0}, 0.15), Pose2{}, 0.0);
  ASSERT_GE(points_near(memory, {1.0, 0.0}, 0.2), 5u);
  // The person walked away: the beams that returned from them now return from the wall behind.
  observe(memory, far_wall, Pose2{}, 0.1);
  EXPECT_EQ(points_near(memory, {1.0, 0.0}, 0.2), 0u);
}

TEST(LocalObstacleMemory, GivesWayToANewerScanThatLooksAtTheSamePlace) {
  LocalObstacleMemory memory;
  observe(memory, wall_ahead(), Pose2{}, 0.0);
  // The wall 3 cm nearer, as one noisy scan had it: the next scan puts it back where it is.
  observe(memory, Scene().polyline({{0.97, -1.0}, {0.97, 1.0}}), Pose2{}, 0.1);
  observe(memory, wall_ahead(), Pose2{}, 0.2);
  ASSERT_TRUE(covers(memory, {1.0, -0.8}, {1.0, 0.8}, 0.1));
  for (const auto& point : memory.points()) {
    if (std::abs(point.position.y()) < 0.8) {  // where the laser, 1 m away, has a beam at every 6 mm
      EXPECT_NEAR(point.position.x(), 1.0, 1e-9) << point.position.y();
      EXPECT_DOUBLE_EQ(point.stamp, 0.2);
    }
  }
}

TEST(LocalObstacleMemory, KeepsWhatANewerScanCannotSeeBecauseSomethingIsInFront) {
  LocalObstacleMemory memory;
  const Scene far_wall = Scene().polyline({{2.0, -2.0}, {2.0, 2.0}});
  observe(memory, far_wall, Pose2{}, 0.0);
  observe(memory, Scene(far_wall).circle({1.0, 0.0}, 0.15), Pose2{}, 0.1);  // a person steps in between
  EXPECT_TRUE(covers(memory, {2.0, -0.2}, {2.0, 0.2}, 0.1));  // the wall in their shadow
}

TEST(LocalObstacleMemory, ForgetsPointsOlderThanTheMaximumAge) {
  LocalObstacleMemory memory;  // max_age 30 s
  observe(memory, wall_ahead(), Pose2{}, 0.0);
  observe(memory, wall_ahead(), kTurnedRound, 29.9);
  EXPECT_GT(points_near(memory, {1.0, 0.0}, 1.0), 0u);
  observe(memory, wall_ahead(), kTurnedRound, 30.1);
  EXPECT_EQ(points_near(memory, {1.0, 0.0}, 1.0), 0u);
}

TEST(LocalObstacleMemory, ForgetsPointsFartherThanTheMaximumDistance) {
  LocalObstacleMemory memory;  // max_distance 3 m
  observe(memory, wall_ahead(), Pose2{}, 0.0);
  observe(memory, wall_ahead(), Pose2{-1.5, 0.0, std::numbers::pi}, 1.0);  // the wall 2.5–2.7 m behind
  EXPECT_TRUE(covers(memory, {1.0, -1.0}, {1.0, 1.0}, 0.1));
  observe(memory, wall_ahead(), Pose2{-2.2, 0.0, std::numbers::pi}, 2.0);  // 3.2 m and more
  EXPECT_EQ(points_near(memory, {1.0, 0.0}, 1.0), 0u);
}

TEST(LocalObstacleMemory, StaysWithinItsBoundWithOneOlderPointPerCell) {
  LocalObstacleMemoryParams params;
  params.max_points = 120;
  LocalObstacleMemory memory(params);
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> coordinate(-2.0, 2.0);
  std::uniform_real_distribution<double> heading(-std::numbers::pi, std::numbers::pi);
  Scene room = Scene().polyline({{-3.0, -3.0}, {3.0, -3.0}, {3.0, 3.0}, {-3.0, 3.0}, {-3.0, -3.0}});
  for (int i = 0; i < 8; ++i) {
    room.circle({coordinate(rng), coordinate(rng)}, 0.1);
  }
  bool bound_reached = false;
  for (int k = 0; k < 100; ++k) {
    observe(memory, room, Pose2{0.3 * coordinate(rng), 0.3 * coordinate(rng), heading(rng)}, 0.1 * k);
    ASSERT_LE(memory.points().size(), 120u);
    bound_reached = bound_reached || memory.points().size() == 120u;
    std::set<std::pair<long, long>> cells;
    for (const auto& point : memory.points()) {
      if (point.stamp < memory.latest_stamp()) {
        const std::pair<long, long> cell{std::lround(std::floor(point.position.x() / 0.05)),
                                         std::lround(std::floor(point.position.y() / 0.05))};
        EXPECT_TRUE(cells.insert(cell).second) << "two older points in one cell after scan " << k;
      }
    }
  }
  EXPECT_TRUE(bound_reached);
}

// Found by the navigator fuzzer: a cell number of a pose far away (or infinite) overflowed an int, which is
// undefined behaviour; cells are counted from the laser's.
TEST(LocalObstacleMemory, TakesAnyPoseTheOdometryGives) {
  LocalObstacleMemory memory;
  const Pose2 far_away{1e12, -1e12, 0.3};
  observe(memory, Scene(), far_away, 0.0);  // nothing to see there
  LaserScan scan = vsnav::testutil::cast_scan(Scene());  // no return: the older point is not looked at again
  scan.stamp = 1.0;
  const std::vector<Eigen::Vector2d> points{{1e12 + 1.0, -1e12}};
  memory.update(scan, far_away, points);
  memory.update(scan, far_away, points);
  EXPECT_EQ(memory.points().size(), 2u);  // this scan's point and the one before, 1 m from the laser
  const Pose2 lost{std::numeric_limits<double>::infinity(), 0.0, 0.0};
  scan.stamp = 2.0;
  memory.update(scan, lost, points);
  EXPECT_TRUE(memory.points().empty());  // nothing is within reach of a laser nowhere
}

TEST(LocalObstacleMemory, RejectsParametersOutOfRangeNamingTheKey) {
  LocalObstacleMemoryParams params;
  params.max_age = 0.0;
  try {
    LocalObstacleMemory memory(params);
    FAIL() << "no ConfigError";
  } catch (const vsnav::ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("safety.memory.max_age"), std::string::npos) << error.what();
  }
}

TEST(LocalObstacleMemory, RejectsCellsTooSmallForItsDistance) {
  LocalObstacleMemoryParams params;
  params.max_distance = 10.0;
  params.cell_size = 0.01;  // a grid of 2003² cells
  try {
    LocalObstacleMemory memory(params);
    FAIL() << "no ConfigError";
  } catch (const vsnav::ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("safety.memory.cell_size"), std::string::npos) << error.what();
  }
}

}  // namespace
