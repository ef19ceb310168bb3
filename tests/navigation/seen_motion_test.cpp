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

// Found in random 35 of the room batch: at its goal the robot crept back 0.3 mm with its rear edge on the border
// of seen space, the sampled edge points further on just inside a view. Here a laser 5.001 m behind the robot's
// rear edge, looking at it: the edge is beyond its range now, and well inside it after 0.8 s of backing.
TEST(SeenMotion, ALeadingEdgeOutsideSeenSpaceNowIsBlindWhateverLiesFurtherOn) {
  SeenSpace seen;
  const Pose2 laser{kRadius + 5.001, 0.0, std::numbers::pi};  // range_max 5 m, facing −x
  seen.update(vsnav::navigation::testscans::urg_scan(0.0), laser);
  const Pose2 robot{0.0, 0.0, std::numbers::pi};  // facing −x: backing goes towards the laser
  ASSERT_TRUE(leading_edge_unseen(-0.4, kRadius, robot, seen));
  ASSERT_FALSE(leading_edge_unseen(-0.4, kRadius, Pose2{0.32, 0.0, std::numbers::pi}, seen));
  EXPECT_TRUE(sweeps_unseen_space({-0.4, 0.0}, kRadius, robot, seen, 0.8, 0.8));
}

TEST(SeenMotion, ForwardPastAnObstacleIntoItsShadowIsNotUnseen) {
  // A wall 0.3 m ahead: the space beyond it is its shadow, looked at; the emergency check is what stops the robot.
  SeenSpace seen;
  seen.update(vsnav::navigation::testscans::urg_scan(0.0, 0.3), Pose2{});
  EXPECT_FALSE(sweeps_unseen_space({0.5, 0.0}, kRadius, Pose2{}, seen, 0.8));
}

}  // namespace
