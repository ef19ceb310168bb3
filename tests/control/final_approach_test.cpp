#include "vsnav/control/final_approach.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "vsnav/control/control_parameters.hpp"
#include "vsnav/control/unicycle.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::control {
namespace {

using geometry::deg_to_rad;
using geometry::Pose2;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kTick = 1.0 / 15.0;  // [s] one command per camera frame

struct Approach {
  Pose2 end;  // goal_T_robot, true
  FinalApproachPhase phase = FinalApproachPhase::approach;
  int back_offs = 0;
  double duration_s = 0.0;
  double largest_heading = 0.0;  // [rad] |θ| over the drive
  double farthest_back = 0.0;    // [m] the least x
  double farthest_ahead = 0.0;   // [m] the largest x
  double longest_stand = 0.0;    // [s] the longest time |υ| stayed under 2 cm/s before moving on (a route's stop)
  bool left_corridor = false;    // the robot left the corridor the approach drives in (final_approach_drives)
  std::string failure;
};

// The approach in closed loop on a unicycle within the base's accelerations, the pose it is given off the true one
// by Gaussian noise of `noise` [m] (and noise / 2 m of heading), for at most `max_s` seconds; the robot cannot go
// farther back than `least_x` [m] (something behind it), behind `crawl_x` [m] backs at 1 cm/s at most (a guard
// slowing it near something), and towards `margin_x` [m] at (x − margin_x) / 1.5 s at most (the safety guard's
// slowdown before its margin).
Approach drive(const Pose2& start, const FinalApproachParams& params = {}, const ServoLawParams& law = {},
               double noise = 0.0, double max_s = 90.0, std::uint32_t seed = 1, double least_x = -1e9,
               double crawl_x = -1e9, double margin_x = -1e9) {
  FinalApproach approach(params, law);
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  Approach result;
  Pose2 pose = start;
  geometry::UnicycleVelocity sent;
  double standing = 0.0;
  for (double t = 0.0; t < max_s; t += kTick) {
    const Pose2 seen{pose.x + noise * gauss(rng), pose.y + noise * gauss(rng), pose.theta + 0.5 * noise * gauss(rng)};
    const geometry::UnicycleVelocity wanted = approach.update(seen, t);
    if (approach.phase() == FinalApproachPhase::reached || approach.phase() == FinalApproachPhase::given_up) {
      break;
    }
    sent = limit_command(wanted, sent, VelocityLimits{}, kTick);
    if (pose.x < crawl_x) {
      sent.linear = std::max(sent.linear, -0.01);
    }
    sent.linear = std::max(sent.linear, -std::max(0.0, pose.x - margin_x) / 1.5);
    if (std::abs(sent.linear) < 0.02) {
      standing += kTick;
    } else {
      result.longest_stand = std::max(result.longest_stand, standing);  // a stand the robot went on from
      standing = 0.0;
    }
    result.left_corridor = result.left_corridor || !final_approach_drives(pose, true, params);
    pose = geometry::integrate_unicycle(pose, sent, kTick);
    pose.x = std::max(pose.x, least_x);
    result.duration_s = t + kTick;
    result.largest_heading = std::max(result.largest_heading, std::abs(geometry::wrap_angle(pose.theta)));
    result.farthest_back = std::min(result.farthest_back, pose.x);
    result.farthest_ahead = std::max(result.farthest_ahead, pose.x);
  }
  result.end = pose;
  result.phase = approach.phase();
  result.back_offs = approach.back_offs();
  result.failure = approach.failure();
  return result;
}

TEST(FinalApproach, FromTheEndOfAnApproachOffToTheSideByFiveTenAndTwentyCentimetresItConvergesWithinTolerance) {
  const ServoLawParams law;
  for (const double lateral : {0.05, 0.10, 0.20}) {
    for (const double heading_deg : {-10.0, 10.0}) {
      for (const double side : {-1.0, 1.0}) {
        const Approach result = drive({-0.02, side * lateral, deg_to_rad(heading_deg)});
        SCOPED_TRACE(testing::Message() << "y " << side * lateral << " m, θ " << heading_deg << "°");
        ASSERT_EQ(result.phase, FinalApproachPhase::reached) << result.failure;
        EXPECT_LT(result.end.translation().norm(), law.goal.position_tolerance);
        EXPECT_LT(std::abs(result.end.theta), law.goal.heading_tolerance);
        // Sideways offsets this large need a back-off: one, backing no farther than the offset needs (a cut to the
        // axis at the bound, then the exponential tail over a few L).
        const FinalApproachParams params;
        EXPECT_EQ(result.back_offs, 1);
        EXPECT_GT(result.farthest_back, -lateral / std::sin(params.max_approach_angle) - 5.0 * params.lateral_length);
        // The poster ahead stays in view: the heading never leaves the axis by much more than its bound.
        EXPECT_LT(result.largest_heading, FinalApproachParams{}.max_approach_angle + deg_to_rad(3.0));
        EXPECT_LT(result.duration_s, 20.0);
      }
    }
  }
}

TEST(FinalApproach, FromTheStagingPoseItDrivesStraightInWithoutBackingOff) {
  const FinalApproachParams params;
  const Approach result = drive({-params.staging_distance, 0.08, deg_to_rad(-5.0)});
  ASSERT_EQ(result.phase, FinalApproachPhase::reached);
  EXPECT_EQ(result.back_offs, 0);
  EXPECT_GE(result.farthest_back, -params.staging_distance - 1e-9);
  EXPECT_LT(result.end.translation().norm(), ServoLawParams{}.goal.position_tolerance);
}

TEST(FinalApproach, ConvergesFromAnyPoseNearTheGoalWithANoisyEstimate) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> along(-0.7, 0.05);
  std::uniform_real_distribution<double> side(-0.25, 0.25);
  std::uniform_real_distribution<double> turned(-deg_to_rad(30.0), deg_to_rad(30.0));
  const ServoLawParams law;
  int back_offs = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const Pose2 start{along(rng), side(rng), turned(rng)};
    const Approach result = drive(start, {}, law, 0.0005, 90.0, static_cast<std::uint32_t>(trial));
    SCOPED_TRACE(testing::Message() << "start " << start.x << ", " << start.y << ", " << start.theta);
    ASSERT_EQ(result.phase, FinalApproachPhase::reached) << result.failure;
    // Within the tolerance of the noisy pose it was given: the truth a noise's width further at most.
    EXPECT_LT(result.end.translation().norm(), law.goal.position_tolerance + 0.002);
    EXPECT_LT(std::abs(result.end.theta), law.goal.heading_tolerance + 0.002);
    EXPECT_LE(result.back_offs, 2);
    back_offs += result.back_offs;
  }
  EXPECT_LT(back_offs, 100);  // most starts have the distance to remove their offset going in
}

TEST(FinalApproach, ABackOffHeldShortOfItsDistanceComesInFromWhereItStopped) {
  // 1.2 cm to the side at the goal needs a back-off to 0.28 m; something 0.24 m behind the goal holds the robot there,
  // from where the offset left on arrival is 1 mm.
  const Approach held = drive({-0.02, 0.012, 0.0}, {}, {}, 0.0, 90.0, 1, -0.24);
  ASSERT_EQ(held.phase, FinalApproachPhase::reached) << held.failure;
  EXPECT_EQ(held.back_offs, 1);
  EXPECT_NEAR(held.farthest_back, -0.24, 1e-9);
  EXPECT_LT(held.end.translation().norm(), ServoLawParams{}.goal.position_tolerance);
  EXPECT_LT(held.duration_s, 30.0);  // 2 s held, not the approach's timeout
}

TEST(FinalApproach, ABackOffSlowedToACrawlEndsThereAsIfHeld) {
  // 1.2 cm to the side at the goal needs a back-off to 0.28 m; 0.1 m behind the goal a guard lets the robot back at
  // 1 cm/s only. The back-off ends within a few centimetres of there instead of crawling on for 18 s.
  const Approach slowed = drive({-0.02, 0.012, 0.0}, {}, {}, 0.0, 90.0, 1, -1e9, -0.1);
  ASSERT_EQ(slowed.phase, FinalApproachPhase::reached) << slowed.failure;
  EXPECT_GT(slowed.farthest_back, -0.15);
  EXPECT_LT(slowed.end.translation().norm(), ServoLawParams{}.goal.position_tolerance);
  EXPECT_LT(slowed.duration_s, 20.0);
}

TEST(FinalApproach, ABackOffThatCannotGoBackGoesThroughTheGoalAndComesInBackwards) {
  // 5 cm to the side at the goal, something 3 cm behind it (or a guard that will not back into space the laser has
  // not seen): the first back-off stalls, the next goes forwards through the goal until the offset can be removed
  // coming back, and the robot docks backwards.
  const FinalApproachParams params;
  const Approach held = drive({-0.02, 0.05, 0.0}, params, {}, 0.0, 90.0, 1, -0.03);
  ASSERT_EQ(held.phase, FinalApproachPhase::reached) << held.failure;
  EXPECT_EQ(held.back_offs, 2);
  EXPECT_GT(held.farthest_ahead, 2.0 * params.lateral_length);
  EXPECT_LT(held.end.translation().norm(), ServoLawParams{}.goal.position_tolerance);
  EXPECT_LT(std::abs(held.end.theta), ServoLawParams{}.goal.heading_tolerance);
  EXPECT_LT(held.largest_heading, params.max_approach_angle + deg_to_rad(3.0));
}

TEST(FinalApproach, ABackOffTheGuardSlowsTowardsItsMarginEndsBeforeTheRobotStands) {
  // 1.2 cm to the side at the goal needs a back-off to 0.28 m; the guard's margin 0.2 m behind the goal slows the
  // robot from 0.15 m before it. The back-off ends while the robot still moves: it never stands for half a second
  // (a stop between a route's legs), though it reverses twice.
  const Approach slowed = drive({-0.02, 0.012, 0.0}, {}, {}, 0.0, 90.0, 1, -1e9, -1e9, -0.2);
  ASSERT_EQ(slowed.phase, FinalApproachPhase::reached) << slowed.failure;
  EXPECT_GT(slowed.farthest_back, -0.2);
  EXPECT_LT(slowed.longest_stand, 0.5);
  EXPECT_LT(slowed.end.translation().norm(), ServoLawParams{}.goal.position_tolerance);
}

TEST(FinalApproach, ABackOffThroughTheGoalStaysInTheCorridorTheApproachDrivesIn) {
  // 13 cm to the side, something 3 cm behind: going through the goal, the offset would need 0.5 m beyond it to be
  // removed; past the corridor's end the goal-reaching law would take over and turn the robot round. The back-off
  // stops short of it and the passes that follow dock the robot.
  const FinalApproachParams params;
  const Approach held = drive({-0.02, 0.13, 0.0}, params, {}, 0.0, 200.0, 1, -0.03);
  ASSERT_EQ(held.phase, FinalApproachPhase::reached) << held.failure;
  EXPECT_FALSE(held.left_corridor);
  EXPECT_GT(held.farthest_ahead, 2.0 * params.lateral_length);
  EXPECT_LT(held.end.translation().norm(), ServoLawParams{}.goal.position_tolerance);
}

TEST(FinalApproach, BackOffsHeldShortThatEachTakeAQuarterOffTheOffsetAreNotCountedAgainstTheLimit) {
  // 20 cm to the side 0.2 m from the goal, something 0.4 m behind it: each pass from there removes part of the
  // offset, more passes than max_back_offs (2 here) bring the robot in.
  FinalApproachParams params;
  params.max_back_offs = 2;
  const Approach held = drive({-0.19, 0.2, 0.0}, params, {}, 0.0, 200.0, 1, -0.4);
  ASSERT_EQ(held.phase, FinalApproachPhase::reached) << held.failure;
  EXPECT_LE(held.back_offs, 2);
  EXPECT_LT(held.end.translation().norm(), ServoLawParams{}.goal.position_tolerance);
}

TEST(FinalApproach, ABackOffGoesAtLeastTwoLBehindTheGoalThoughTheEstimateShowsNoOffsetJustBehindIt) {
  // The estimate's error changes from view to view: here the views at the goal show its 1.2 cm offset, those from
  // 2 cm back none. The back-off does not end on the first view that shows none.
  const ServoLawParams law;
  FinalApproach approach({}, law);
  Pose2 pose{-0.005, 0.012, 0.0};
  geometry::UnicycleVelocity sent;
  double farthest_back = 0.0;
  bool backed_off = false;
  for (double t = 0.0; t < 30.0; t += kTick) {
    const Pose2 seen{pose.x, pose.x > -0.02 ? pose.y : 0.0, pose.theta};
    sent = limit_command(approach.update(seen, t), sent, VelocityLimits{}, kTick);
    backed_off = backed_off || approach.phase() == FinalApproachPhase::back_off;
    if (backed_off && approach.phase() != FinalApproachPhase::back_off) {
      break;  // the first back-off is over
    }
    pose = geometry::integrate_unicycle(pose, sent, kTick);
    farthest_back = std::min(farthest_back, pose.x);
  }
  ASSERT_TRUE(backed_off);
  EXPECT_LT(farthest_back, -2.0 * FinalApproachParams{}.lateral_length);
}

TEST(FinalApproach, HoldsWhileSomethingElseDrivesCountingNoBackOffAndStoppingItsClock) {
  // An avoidance takes the robot past the goal and back for 100 s, 3 cm to its side: arrivals the approach would back
  // off from, had it driven. Then it drives, from where the avoidance left the robot, and docks.
  const ServoLawParams law;
  FinalApproach approach({}, law);
  approach.update({-0.3, 0.03, 0.0}, 0.0);  // it has begun: its clock runs
  double t = kTick;
  for (; t < 100.0; t += kTick) {
    const Pose2 passing{0.2 * std::sin(0.2 * t), 0.03, 0.0};
    approach.hold(passing, t);
    ASSERT_EQ(approach.phase(), FinalApproachPhase::approach);
  }
  EXPECT_EQ(approach.back_offs(), 0);
  Pose2 pose{-0.3, 0.03, 0.0};
  geometry::UnicycleVelocity sent;
  for (; t < 200.0 && approach.phase() != FinalApproachPhase::reached; t += kTick) {
    const geometry::UnicycleVelocity wanted = approach.update(pose, t);
    ASSERT_NE(approach.phase(), FinalApproachPhase::given_up) << approach.failure();  // no timeout: it held
    sent = limit_command(wanted, sent, VelocityLimits{}, kTick);
    pose = geometry::integrate_unicycle(pose, sent, kTick);
  }
  EXPECT_EQ(approach.phase(), FinalApproachPhase::reached);
  EXPECT_LT(pose.translation().norm(), law.goal.position_tolerance);
}

TEST(FinalApproach, HoldingItArrivesWhereverTheRobotIsBroughtWithinToleranceAndLeavesTheArrivalWhenTakenOff) {
  FinalApproach approach({}, ServoLawParams{});
  approach.hold({-0.002, 0.003, 0.001}, 0.0);
  EXPECT_EQ(approach.phase(), FinalApproachPhase::reached);
  approach.hold({0.05, -0.02, 0.2}, 0.1);  // the avoidance took it away
  EXPECT_EQ(approach.phase(), FinalApproachPhase::approach);
}

TEST(FinalApproach, AWiderToleranceStopsWithoutBackingOffFromAnOffsetWithinIt) {
  ServoLawParams law;
  law.goal.position_tolerance = 0.03;
  const Approach wide = drive({-0.01, 0.015, 0.0}, {}, law);
  ASSERT_EQ(wide.phase, FinalApproachPhase::reached);
  EXPECT_EQ(wide.back_offs, 0);
  EXPECT_NEAR(wide.end.y, 0.015, 0.003);  // it did not need to move sideways

  const Approach tight = drive({-0.01, 0.015, 0.0});
  ASSERT_EQ(tight.phase, FinalApproachPhase::reached);
  EXPECT_EQ(tight.back_offs, 1);
  EXPECT_LT(tight.end.translation().norm(), ServoLawParams{}.goal.position_tolerance);
}

TEST(FinalApproach, GivesUpAfterItsBackOffsSayingWhyWithTheParametersToChange) {
  // A floor that pushes the robot sideways by 1 cm/s: no approach along the axis can remove that.
  FinalApproachParams params;
  params.max_back_offs = 2;
  FinalApproach approach(params, ServoLawParams{});
  Pose2 pose{-0.3, 0.0, 0.0};
  geometry::UnicycleVelocity sent;
  for (double t = 0.0; t < 60.0 && approach.phase() != FinalApproachPhase::given_up; t += kTick) {
    sent = limit_command(approach.update(pose, t), sent, VelocityLimits{}, kTick);
    pose = geometry::integrate_unicycle(pose, sent, kTick);
    pose.y += 0.01 * kTick;
  }
  ASSERT_EQ(approach.phase(), FinalApproachPhase::given_up);
  EXPECT_EQ(approach.back_offs(), 2);
  const std::string& failure = approach.failure();
  EXPECT_THAT(failure, HasSubstr("could not bring the robot within 1 cm (servo.goal.position_tolerance)"));
  EXPECT_THAT(failure, HasSubstr("(servo.goal.heading_tolerance)"));
  EXPECT_THAT(failure, HasSubstr("after 2 back-offs (servo.final_approach.max_back_offs)"));
  EXPECT_THAT(failure, HasSubstr("to the side"));
}

TEST(FinalApproach, GivesUpAfterItsTimeoutWhenTheRobotDoesNotMove) {
  FinalApproachParams params;
  params.timeout = 5.0;
  FinalApproach approach(params, ServoLawParams{});
  const Pose2 held{-0.3, 0.02, 0.0};  // a base that does not execute the commands
  double t = 0.0;
  for (; t < 10.0 && approach.phase() != FinalApproachPhase::given_up; t += kTick) {
    approach.update(held, t);
  }
  ASSERT_EQ(approach.phase(), FinalApproachPhase::given_up);
  EXPECT_NEAR(t, 5.0, 3 * kTick);
  EXPECT_THAT(approach.failure(), HasSubstr("had not arrived after 5 s of driving it (servo.final_approach.timeout)"));
  EXPECT_EQ(approach.update(held, t).linear, 0.0);  // and stays given up
}

TEST(FinalApproach, BacksOffAlongTheAxisAndComesInTurnedTowardsIt) {
  FinalApproach approach({}, ServoLawParams{});
  // Backing (υ < 0) from the left of the axis, turned right: the robot turns back parallel to the axis.
  const geometry::UnicycleVelocity backing = approach.update({-0.01, 0.05, -0.1}, 0.0);
  EXPECT_EQ(approach.phase(), FinalApproachPhase::back_off);
  EXPECT_LT(backing.linear, 0.0);
  EXPECT_GT(backing.angular, 0.0);
  // Far enough back, it comes in (υ > 0) turning right, towards the axis.
  const geometry::UnicycleVelocity coming = approach.update({-0.6, 0.05, 0.0}, 0.1);
  EXPECT_EQ(approach.phase(), FinalApproachPhase::approach);
  EXPECT_GT(coming.linear, 0.0);
  EXPECT_LT(coming.angular, 0.0);
}

TEST(OffsetOnArrival, NeverGrowsFallsAtTheBoundThenExponentially) {
  const FinalApproachParams params;
  EXPECT_DOUBLE_EQ(offset_on_arrival(0.1, 0.0, params), 0.1);
  EXPECT_DOUBLE_EQ(offset_on_arrival(-0.1, -1.0, params), 0.1);
  // Far outside the funnel the heading is at its bound: the offset falls by sin(bound) per metre at most.
  EXPECT_NEAR(offset_on_arrival(0.3, 0.2, params), 0.3 - 0.2 * std::sin(params.max_approach_angle), 0.005);
  // Within L·tan(bound) of the axis, exponentially over L.
  EXPECT_NEAR(offset_on_arrival(0.01, 0.3, params), 0.01 * std::exp(-3.0), 0.0003);
  double previous = INFINITY;
  for (double d = 0.0; d < 2.0; d += 0.01) {
    const double offset = offset_on_arrival(0.3, d, params);
    EXPECT_LE(offset, previous);
    previous = offset;
  }
}

TEST(FinalApproachDrives, TakesOverNearTheStagingPoseOrTheAxisAndHoldsOnUntilTwiceAsFar) {
  const FinalApproachParams params;  // staging 0.5 m behind, radius 0.2 m
  EXPECT_FALSE(final_approach_drives({-1.0, 0.0, 0.0}, false, params));
  EXPECT_TRUE(final_approach_drives({-0.65, 0.05, 0.0}, false, params));
  EXPECT_TRUE(final_approach_drives({-0.2, 0.15, 0.0}, false, params));   // near the axis, inside the staging pose
  EXPECT_FALSE(final_approach_drives({-0.2, 0.3, 0.0}, false, params));   // beside the goal
  EXPECT_FALSE(final_approach_drives({0.3, 0.0, 0.0}, false, params));    // past it
  EXPECT_TRUE(final_approach_drives({-0.2, 0.3, 0.0}, true, params));     // once approaching, twice as far
  EXPECT_TRUE(final_approach_drives({-0.85, 0.0, 0.0}, true, params));
  EXPECT_FALSE(final_approach_drives({-0.95, 0.0, 0.0}, true, params));
  EXPECT_FALSE(final_approach_drives({-0.2, 0.45, 0.0}, true, params));
  const Pose2 staging = staging_T_robot({-0.5, 0.1, 0.2}, params);
  EXPECT_NEAR(staging.x, 0.0, 1e-12);
  EXPECT_NEAR(staging.y, 0.1, 1e-12);
  EXPECT_NEAR(staging.theta, 0.2, 1e-12);
}

TEST(FinalApproach, RefusesParametersOutOfRangeNamingTheKey) {
  FinalApproachParams params;
  params.max_back_offs = 0;
  EXPECT_THAT([&] { FinalApproach(params, ServoLawParams{}); },
              ThrowsMessage<ConfigError>(HasSubstr("servo.final_approach.max_back_offs")));
  params = {};
  params.max_approach_angle = 2.0;
  EXPECT_THAT([&] { validate(params); }, ThrowsMessage<ConfigError>(HasSubstr("servo.final_approach.max_approach_angle")));
  ServoLawParams law;
  law.goal.heading_tolerance = 0.0;
  EXPECT_THAT([&] { FinalApproach({}, law); }, ThrowsMessage<ConfigError>(HasSubstr("servo.goal.heading_tolerance")));
}

}  // namespace
}  // namespace vsnav::control
