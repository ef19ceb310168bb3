#include "vsnav/laser/seen_space.hpp"

#include <gtest/gtest.h>

#include <cmath>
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
  LaserScan scan = vsnav::testutil::cast_scan(vsnav::testutil::seen_from(world, odom_T_laser));
  scan.stamp = stamp;
  return scan;
}

// A 4 × 4 m room round the origin.
Scene room() { return Scene().polyline({{-2.0, -2.0}, {2.0, -2.0}, {2.0, 2.0}, {-2.0, 2.0}, {-2.0, -2.0}}); }

TEST(SeenSpace, SeesTheFieldOfViewOutToTheMaximumRangeShadowsIncluded) {
  SeenSpace space;
  space.update(scan_of(Scene(room()).circle({1.0, 0.0}, 0.2), Pose2{}, 0.0), Pose2{});
  EXPECT_TRUE(space.seen({0.5, 0.0}));    // between the laser and the post
  EXPECT_TRUE(space.seen({1.5, 0.0}));    // in the post's shadow: the post is what is there
  EXPECT_TRUE(space.seen({-0.5, 1.0}));   // 117° to the left: inside the 240°
  EXPECT_FALSE(space.seen({-0.5, 0.0}));  // behind the laser, outside them
  EXPECT_FALSE(space.seen({-0.5, 0.2}));
  EXPECT_FALSE(space.seen({5.1, 0.0}));   // beyond range_max (5 m)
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
  SeenSpace space;  // max_age 30 s
  space.update(scan_of(room(), Pose2{}, 0.0), Pose2{});
  const Pose2 turned{0.0, 0.0, std::numbers::pi};
  space.update(scan_of(room(), turned, 29.9), turned);
  EXPECT_TRUE(space.seen({0.5, 0.0}));
  space.update(scan_of(room(), turned, 30.1), turned);
  EXPECT_FALSE(space.seen({0.5, 0.0}));
  EXPECT_TRUE(space.seen({-0.5, 0.0}));
}

TEST(SeenSpace, ALaterScanFromTheSamePlaceReplacesTheLatestViewAndKeepsTheFirst) {
  SeenSpace space;
  space.update(scan_of(room(), Pose2{}, 0.0), Pose2{});
  const Pose2 nudged{0.05, 0.0, 0.1};  // under view_spacing and view_turn
  space.update(scan_of(room(), nudged, 0.1), nudged);
  space.update(scan_of(room(), nudged, 0.2), nudged);
  EXPECT_EQ(space.views(), 2u);  // the first, kept, and the latest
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
