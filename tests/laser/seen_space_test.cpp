#include "vsnav/laser/seen_space.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "scan_scenes.hpp"
#include "vsnav/error.hpp"

namespace {

using vsnav::geometry::Pose2;
using vsnav::laser::LaserScan;
using vsnav::laser::SeenSpace;
using vsnav::laser::SeenSpaceParams;
using vsnav::testutil::Scene;

// `world` (odometry frame) as the laser at `odom_T_laser` sees it, at `stamp`.
LaserScan scan_of(const Scene& world, const Pose2& odom_T_laser, double stamp) {
  const Pose2 laser_T_odom = odom_T_laser.inverse();
  Scene local;
  for (const auto& segment : world.segments) {
    local.segments.push_back({laser_T_odom * segment.a, laser_T_odom * segment.b});
  }
  for (const auto& circle : world.circles) {
    local.circles.push_back({laser_T_odom * circle.centre, circle.radius});
  }
  LaserScan scan = vsnav::testutil::cast_scan(local);
  scan.stamp = stamp;
  return scan;
}

// A 4 × 4 m room round the origin.
Scene room() { return Scene().polyline({{-2.0, -2.0}, {2.0, -2.0}, {2.0, 2.0}, {-2.0, 2.0}, {-2.0, -2.0}}); }

TEST(SeenSpace, SeesTheFreeSpaceInFrontOfTheReturnsWithinTheFieldOfView) {
  SeenSpace space;
  space.update(scan_of(Scene(room()).circle({1.0, 0.0}, 0.2), Pose2{}, 0.0), Pose2{});
  EXPECT_TRUE(space.seen({0.5, 0.0}));    // between the laser and the post
  EXPECT_FALSE(space.seen({1.5, 0.0}));   // in the post's shadow
  EXPECT_TRUE(space.seen({1.5, 1.0}));    // beside it
  EXPECT_FALSE(space.seen({2.5, 1.0}));   // beyond the wall
  EXPECT_FALSE(space.seen({-0.5, 0.0}));  // behind the laser, outside its 240°
  EXPECT_TRUE(space.seen({-0.5, 1.0}));   // 117° to the left: inside them
}

TEST(SeenSpace, KeepsWhatItSawBeforeTheRobotTurnedRound) {
  SeenSpace space;
  space.update(scan_of(room(), Pose2{}, 0.0), Pose2{});
  const Pose2 turned{0.0, 0.0, std::numbers::pi};
  space.update(scan_of(room(), turned, 0.1), turned);
  EXPECT_EQ(space.views(), 2u);  // turned 180°: a new view
  EXPECT_TRUE(space.seen({0.5, 0.0}));   // behind now, ahead before
  EXPECT_TRUE(space.seen({-0.5, 0.0}));  // ahead now
}

TEST(SeenSpace, ForgetsViewsOlderThanTheMaximumAge) {
  SeenSpace space;  // max_age 10 s
  space.update(scan_of(room(), Pose2{}, 0.0), Pose2{});
  const Pose2 turned{0.0, 0.0, std::numbers::pi};
  space.update(scan_of(room(), turned, 9.9), turned);
  EXPECT_TRUE(space.seen({0.5, 0.0}));
  space.update(scan_of(room(), turned, 10.1), turned);
  EXPECT_FALSE(space.seen({0.5, 0.0}));
  EXPECT_TRUE(space.seen({-0.5, 0.0}));
}

TEST(SeenSpace, NoEchoIsFreeOutToTheMaximumRangeButNaNIsNotSeen) {
  LaserScan scan = vsnav::testutil::urg04lx_scan_header();  // every beam: +inf, no echo; range_max 5 m
  SeenSpace no_echo;
  no_echo.update(scan, Pose2{});
  EXPECT_TRUE(no_echo.seen({4.9, 0.0}));
  EXPECT_FALSE(no_echo.seen({5.1, 0.0}));
  scan.ranges.assign(scan.ranges.size(), std::numeric_limits<double>::quiet_NaN());
  SeenSpace no_information;
  no_information.update(scan, Pose2{});
  EXPECT_FALSE(no_information.seen({1.0, 0.0}));
}

TEST(SeenSpace, ALaterScanFromTheSamePlaceReplacesTheLatestViewAndKeepsTheFirst) {
  SeenSpace space;
  space.update(scan_of(room(), Pose2{}, 0.0), Pose2{});
  const Pose2 nudged{0.05, 0.0, 0.1};  // under view_spacing and view_turn
  space.update(scan_of(room(), nudged, 0.1), nudged);
  space.update(scan_of(room(), nudged, 0.2), nudged);
  EXPECT_EQ(space.views(), 2u);  // the first, kept, and the latest
}

TEST(SeenSpace, ASingleDroppedReturnDoesNotBlindItsBearing) {
  LaserScan scan = scan_of(room(), Pose2{}, 0.0);
  const std::size_t ahead = 341;  // the beam nearest to straight ahead
  scan.ranges[ahead] = std::numeric_limits<double>::quiet_NaN();
  SeenSpace one_dropped;
  one_dropped.update(scan, Pose2{});
  EXPECT_TRUE(one_dropped.seen({1.0, 0.0}));
  for (std::size_t i = ahead - 1; i <= ahead + 1; ++i) {
    scan.ranges[i] = std::numeric_limits<double>::quiet_NaN();
  }
  SeenSpace three_dropped;
  three_dropped.update(scan, Pose2{});
  EXPECT_FALSE(three_dropped.seen({1.0, 0.0}));
}

TEST(SeenSpace, KeepsAtMostItsBoundOfViewsAndTheLatest) {
  SeenSpaceParams params;
  params.max_views = 5;
  SeenSpace space(params);
  for (int k = 0; k < 20; ++k) {
    const Pose2 pose{0.0, 0.0, 0.5 * k};
    space.update(scan_of(room(), pose, 0.1 * k), pose);
    EXPECT_LE(space.views(), 6u);
  }
  EXPECT_EQ(space.views(), 5u);  // each scan turned 0.5 rad: every one was kept
}

TEST(SeenSpace, RejectsParametersOutOfRangeNamingTheKey) {
  SeenSpaceParams params;
  params.view_spacing = -1.0;
  try {
    SeenSpace space(params);
    FAIL() << "no ConfigError";
  } catch (const vsnav::ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("safety.seen_space.view_spacing"), std::string::npos) << error.what();
  }
}

}  // namespace
