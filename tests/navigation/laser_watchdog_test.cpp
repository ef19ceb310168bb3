#include "vsnav/navigation/laser_watchdog.hpp"

#include <gtest/gtest.h>

#include <random>

#include "test_scans.hpp"
#include "vsnav/error.hpp"

namespace {

using vsnav::geometry::Pose2;
using vsnav::navigation::LaserWatchdog;

// A 240° scan of a wall 2 m ahead, each beam with 1 cm of noise from `rng`: what a live laser gives.
vsnav::laser::LaserScan live_scan(double stamp, std::mt19937_64& rng) {
  vsnav::laser::LaserScan scan = vsnav::navigation::testscans::urg_scan(stamp);
  std::normal_distribution<double> noise(0.0, 0.01);
  for (double& range : scan.ranges) {
    range = 2.0 + noise(rng);
  }
  return scan;
}

TEST(LaserWatchdog, HasNoHealthyLaserBeforeTheFirstScan) {
  const LaserWatchdog watchdog(0.35, 4);
  EXPECT_FALSE(watchdog.has_scan());
  EXPECT_FALSE(watchdog.health(0.0).ok);
  EXPECT_FALSE(watchdog.health(0.0).frozen);
}

TEST(LaserWatchdog, ALaserIsStaleOnceItsLastScanIsOlderThanTheTimeout) {
  std::mt19937_64 rng(1);
  LaserWatchdog watchdog(0.35, 4);
  EXPECT_TRUE(watchdog.admit(live_scan(1.0, rng), Pose2{}));
  EXPECT_TRUE(watchdog.health(1.0).ok);
  EXPECT_TRUE(watchdog.health(1.34).ok);
  EXPECT_FALSE(watchdog.health(1.36).ok);
  EXPECT_FALSE(watchdog.health(1.36).frozen);
  // A scan no newer than the last one is not new data, and does not make the laser fresh again.
  EXPECT_FALSE(watchdog.admit(live_scan(1.0, rng), Pose2{0.1, 0.0, 0.0}));
  EXPECT_FALSE(watchdog.health(1.36).ok);
  EXPECT_TRUE(watchdog.admit(live_scan(1.3, rng), Pose2{0.1, 0.0, 0.0}));
  EXPECT_TRUE(watchdog.health(1.36).ok);
}

TEST(LaserWatchdog, RepeatedRangesWhileTheRobotMovesAreAFrozenLaserUntilTheyChange) {
  std::mt19937_64 rng(2);
  const int frozen_scans = 4;
  LaserWatchdog watchdog(0.35, frozen_scans);
  const vsnav::laser::LaserScan last = live_scan(0.0, rng);
  double stamp = 0.0;
  for (int repeat = 1; repeat <= frozen_scans; ++repeat) {
    vsnav::laser::LaserScan scan = last;
    scan.stamp = stamp += 0.1;
    EXPECT_EQ(watchdog.admit(scan, Pose2{0.05 * repeat, 0.0, 0.0}), repeat == 1) << repeat;
    EXPECT_EQ(watchdog.health(stamp).frozen, repeat == frozen_scans) << repeat;
    EXPECT_EQ(watchdog.health(stamp).ok, repeat < frozen_scans) << repeat;
  }
  EXPECT_TRUE(watchdog.admit(live_scan(stamp += 0.1, rng), Pose2{0.3, 0.0, 0.0}));
  EXPECT_FALSE(watchdog.health(stamp).frozen);
  EXPECT_TRUE(watchdog.health(stamp).ok);
}

TEST(LaserWatchdog, RepeatedRangesOfARobotAtRestAreNotAFrozenLaser) {
  std::mt19937_64 rng(3);
  LaserWatchdog watchdog(0.35, 2);
  vsnav::laser::LaserScan scan = live_scan(0.1, rng);
  watchdog.admit(scan, Pose2{});
  for (int repeat = 0; repeat < 5; ++repeat) {
    scan.stamp += 0.1;
    EXPECT_FALSE(watchdog.admit(scan, Pose2{}));
    EXPECT_TRUE(watchdog.health(scan.stamp).ok) << repeat;
  }
}

TEST(LaserWatchdog, RefusesAScanItCannotInterpretBeforeKeepingAnythingOfIt) {
  std::mt19937_64 rng(4);
  LaserWatchdog watchdog(0.35, 4);
  vsnav::laser::LaserScan scan = live_scan(0.5, rng);
  scan.angle_increment = -0.01;
  EXPECT_THROW(watchdog.admit(scan, Pose2{}), vsnav::InputError);
  EXPECT_FALSE(watchdog.has_scan());
}

}  // namespace
