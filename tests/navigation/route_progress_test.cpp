#include "vsnav/navigation/route_progress.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "vsnav/error.hpp"
#include "test_routes.hpp"

namespace {

using vsnav::geometry::Pose2;
using vsnav::navigation::Command;
using vsnav::navigation::Route;
using vsnav::navigation::RouteParams;
using vsnav::navigation::RouteProgress;
using vsnav::navigation::testroutes::key_view;

// Key views taught at the given steps, each from the one before (the first from where teaching began).
Route route_of(const std::vector<Pose2>& steps) {
  Route route;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    route.key_views.push_back(key_view(static_cast<unsigned>(i + 1), steps[i]));
  }
  return route;
}

TEST(RouteProgress, PassesAnIntermediateKeyViewWithinTheToleranceAndNeverTheLast) {
  RouteProgress progress(route_of({{2.0, 0.0, 0.0}, {2.0, 1.0, 1.0}, {1.5, 0.0, 0.0}}));  // tolerance 0.25 m
  const Pose2 odom;
  EXPECT_FALSE(progress.update(0.0, Pose2{-0.3, 0.0, 0.1}, odom, {}));
  EXPECT_FALSE(progress.update(0.1, std::nullopt, odom, {}));  // no estimate of where the key view is
  EXPECT_EQ(progress.leg(), 0u);
  EXPECT_FALSE(progress.odom_T_key().has_value());
  EXPECT_TRUE(progress.update(0.2, Pose2{-0.2, 0.1, 0.1}, odom, {}));
  EXPECT_EQ(progress.leg(), 1u);
  EXPECT_TRUE(progress.update(0.3, Pose2{0.1, -0.1, 0.0}, odom, {}));  // ahead of it counts as passed too
  EXPECT_TRUE(progress.on_last_leg());
  EXPECT_FALSE(progress.update(0.4, Pose2{0.0, 0.0, 0.0}, odom, {}));  // the goal is docked at, not passed
  EXPECT_EQ(progress.leg(), 2u);
}

TEST(RouteProgress, DockingAtEachKeyViewSwitchesOnlyOnceDocked) {
  vsnav::navigation::RouteParams params;
  params.dock_at_each_key = true;
  RouteProgress progress(route_of({{2.0, 0.0, 0.0}, {1.5, 0.0, 0.0}}), params);
  const Pose2 odom;
  EXPECT_FALSE(progress.update(0.0, Pose2{-0.1, 0.0, 0.0}, odom, {}, false));  // within the pass tolerance
  EXPECT_FALSE(progress.update(0.1, std::nullopt, odom, {}, true));
  EXPECT_EQ(progress.leg(), 0u);
  EXPECT_TRUE(progress.update(0.2, Pose2{-0.01, 0.0, 0.0}, odom, {}, true));
  EXPECT_EQ(progress.leg(), 1u);
}

TEST(RouteProgress, TheNextKeyViewIsWhereTheTaughtPoseFromTheOnePassedPutsIt) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const auto random_pose = [&](double reach) { return Pose2{reach * unit(random), reach * unit(random), 3.0 * unit(random)}; };
  for (int trial = 0; trial < 100; ++trial) {
    const Pose2 first = random_pose(5.0);
    const Pose2 step = random_pose(3.0);
    RouteProgress progress(route_of({first, step}));
    // The robot near the first key view (estimated exactly), its odometry in a frame of its own.
    const Pose2 world_T_key = first;
    const Pose2 key_T_robot{0.15 * unit(random), 0.15 * unit(random), 0.5 * unit(random)};
    const Pose2 odom_T_world = random_pose(10.0);
    const Pose2 odom_T_robot = odom_T_world * world_T_key * key_T_robot;
    ASSERT_TRUE(progress.update(1.0, key_T_robot, odom_T_robot, {}));
    ASSERT_TRUE(progress.odom_T_key().has_value());
    const Pose2 expected = odom_T_world * world_T_key * step;
    EXPECT_NEAR(progress.odom_T_key()->x, expected.x, 1e-9) << trial;
    EXPECT_NEAR(progress.odom_T_key()->y, expected.y, 1e-9) << trial;
    EXPECT_NEAR(std::remainder(progress.odom_T_key()->theta - expected.theta, 2.0 * std::acos(-1.0)), 0.0, 1e-9)
        << trial;
  }
}

TEST(RouteProgress, TheSwitchFadesTheCommandSentBeforeIntoTheNewLegsWithoutAJump) {
  RouteProgress progress(route_of({{2.0, 0.0, 0.0}, {2.0, 0.0, 0.0}}), RouteParams{0.25, 1.0});
  const Command leg_command{0.1, -0.5};
  EXPECT_EQ(progress.blend(0.0, leg_command).linear, 0.1);  // no switch yet: the leg's own
  const Command sent{0.3, 0.2};
  ASSERT_TRUE(progress.update(5.0, Pose2{-0.1, 0.0, 0.0}, Pose2{}, sent));
  EXPECT_NEAR(progress.blend(5.0, leg_command).linear, 0.3, 1e-12);  // at the switch: what was sent
  EXPECT_NEAR(progress.blend(5.5, leg_command).linear, 0.2, 1e-12);
  EXPECT_NEAR(progress.blend(5.5, leg_command).angular, -0.15, 1e-12);
  EXPECT_NEAR(progress.blend(6.0, leg_command).angular, -0.5, 1e-12);
  EXPECT_NEAR(progress.blend(9.0, leg_command).angular, -0.5, 1e-12);
  // Per camera tick (15 Hz), the change stays within the base's default acceleration bounds (1 m/s², 4 rad/s²).
  constexpr double dt = 1.0 / 15.0;
  for (double t = 5.0; t < 6.2; t += dt) {
    const Command a = progress.blend(t, leg_command);
    const Command b = progress.blend(t + dt, leg_command);
    EXPECT_LE(std::abs(b.linear - a.linear), 1.0 * dt) << t;
    EXPECT_LE(std::abs(b.angular - a.angular), 4.0 * dt) << t;
  }
}

TEST(RouteProgress, TowardsAnIntermediateKeyViewAbeamOrBehindTheRobotTurnsOnAnArcNotOnTheSpot) {
  RouteParams params;
  params.pass_speed = 0.1;
  RouteProgress progress(route_of({{2.0, 0.0, 0.0}, {2.0, 0.0, 0.0}}), params);
  const Command turning{0.0, 1.0};  // the goal law turning on the spot
  // key_T_robot: the key view 1 m ahead, abeam on the left, 120° to the left, straight behind.
  EXPECT_NEAR(progress.passing_command(turning, Pose2{-1.0, 0.0, 0.0}).linear, 0.1, 1e-12);
  EXPECT_NEAR(progress.passing_command(turning, Pose2{0.0, -1.0, 0.0}).linear, 0.05, 1e-12);
  EXPECT_NEAR(progress.passing_command(turning, Pose2{0.0, -1.0, -std::acos(-1.0) / 6.0}).linear, 0.025, 1e-12);
  EXPECT_NEAR(progress.passing_command(turning, Pose2{1.0, 0.0, 0.0}).linear, 0.0, 1e-12);
  EXPECT_EQ(progress.passing_command(turning, Pose2{0.0, -1.0, 0.0}).angular, 1.0);  // the law's turn rate
  EXPECT_EQ(progress.passing_command({0.3, 0.2}, Pose2{-1.0, 0.0, 0.0}).linear, 0.3);  // faster already
  // The last key view is docked at: the goal law's own command.
  ASSERT_TRUE(progress.update(1.0, Pose2{-0.1, 0.0, 0.0}, Pose2{}, {}));
  EXPECT_EQ(progress.passing_command(turning, Pose2{0.0, -1.0, 0.0}).linear, 0.0);
}

TEST(RouteProgress, DockingAtEachKeyViewHasNoPassingSpeed) {
  RouteParams params;
  params.dock_at_each_key = true;
  const RouteProgress progress(route_of({{2.0, 0.0, 0.0}, {2.0, 0.0, 0.0}}), params);
  EXPECT_EQ(progress.passing_command({0.0, 1.0}, Pose2{0.0, -1.0, 0.0}).linear, 0.0);
}

TEST(RouteProgress, ParametersOutOfRangeNameTheirKey) {
  try {
    RouteProgress progress(route_of({{1.0, 0.0, 0.0}, {1.0, 0.0, 0.0}}), RouteParams{0.0, 1.0});
    FAIL() << "no error";
  } catch (const vsnav::ConfigError& e) {
    EXPECT_EQ(e.key_path(), "route.pass_tolerance");
  }
  RouteParams negative_speed;
  negative_speed.pass_speed = -0.1;
  EXPECT_THROW(RouteProgress(route_of({{1.0, 0.0, 0.0}, {1.0, 0.0, 0.0}}), negative_speed), vsnav::ConfigError);
  EXPECT_THROW(RouteProgress(Route{}), vsnav::InputError);
}

}  // namespace
