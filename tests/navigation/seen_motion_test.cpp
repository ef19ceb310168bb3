#include "vsnav/navigation/seen_motion.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "test_scans.hpp"

namespace {

using vsnav::geometry::Pose2;
using vsnav::laser::SeenSpace;
using vsnav::navigation::leading_edge_unseen;
using vsnav::navigation::sweeps_unseen_space;

constexpr double kRadius = 0.25;

// The space a 240° laser at the origin, facing +x, sees with nothing within its 5 m.
SeenSpace open_space_ahead() {
  SeenSpace seen;
  seen.update(vsnav::navigation::testscans::urg_scan(0.0), Pose2{});
  return seen;
}

TEST(SeenMotion, TheLeadingEdgeIsSeenAheadAndUnseenBehind) {
  const SeenSpace seen = open_space_ahead();
  EXPECT_FALSE(leading_edge_unseen(0.2, kRadius, Pose2{}, seen));
  EXPECT_TRUE(leading_edge_unseen(-0.2, kRadius, Pose2{}, seen));
  EXPECT_FALSE(leading_edge_unseen(0.0, kRadius, Pose2{}, seen));  // at rest nothing leads
}

TEST(SeenMotion, BackingUpSweepsUnseenSpaceAndDrivingOnDoesNot) {
  const SeenSpace seen = open_space_ahead();
  EXPECT_TRUE(sweeps_unseen_space({-0.1, 0.0}, kRadius, Pose2{}, seen, 0.8));
  EXPECT_FALSE(sweeps_unseen_space({0.3, 0.5}, kRadius, Pose2{}, seen, 0.8));
  EXPECT_FALSE(sweeps_unseen_space({0.0, 1.0}, kRadius, Pose2{}, seen, 0.8));  // a turn on the spot
}

TEST(SeenMotion, BackingIntoSpaceSeenBeforeTheTurnIsAllowed) {
  SeenSpace seen = open_space_ahead();
  const Pose2 turned{0.0, 0.0, std::numbers::pi};
  seen.update(vsnav::navigation::testscans::urg_scan(0.1), turned);
  EXPECT_FALSE(sweeps_unseen_space({-0.1, 0.0}, kRadius, turned, seen, 0.8));  // towards +x, seen at first
  EXPECT_FALSE(leading_edge_unseen(-0.1, kRadius, turned, seen));
}

TEST(SeenMotion, ForwardPastAnObstacleIntoItsShadowIsNotUnseen) {
  // A wall 0.3 m ahead: the space beyond it is its shadow, looked at; the emergency check is what stops the robot.
  SeenSpace seen;
  seen.update(vsnav::navigation::testscans::urg_scan(0.0, 0.3), Pose2{});
  EXPECT_FALSE(sweeps_unseen_space({0.5, 0.0}, kRadius, Pose2{}, seen, 0.8));
}

}  // namespace
