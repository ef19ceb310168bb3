// The shortest collision-free path against cases whose answer is known in closed form, and its invariants on
// random scenarios.

#include "vsnav/sim/shortest_path.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/random.hpp"
#include "test_worlds.hpp"
#include "vsnav/error.hpp"
#include "vsnav/sim/scenario_generator.hpp"

namespace vsnav::sim {
namespace {

using ::testing::HasSubstr;

constexpr double kRadius = 0.25;
// The 32-sided polygon circumscribed about a circle is tan(π/32)·32/π − 1 = 0.32 % longer round it; a path
// that follows part of an arc is at most that much longer along it.
const double kArcExcess = std::tan(std::numbers::pi / 32) * 32 / std::numbers::pi - 1.0;

// Every straight piece of `path` keeps at least `radius` from every surface.
void expect_collision_free(const World& world, const FreePath& path, double radius) {
  for (std::size_t i = 1; i < path.waypoints.size(); ++i) {
    EXPECT_GE(segment_clearance(world, path.waypoints[i - 1], path.waypoints[i]), radius - 1e-9) << "segment " << i;
  }
}

TEST(ShortestFreePath, IsTheStraightLineWhenNothingIsInTheWay) {
  const World world = testworlds::room();
  const auto path = shortest_free_path(world, {0.0, 0.0}, {8.0, 0.5}, kRadius);
  ASSERT_TRUE(path.has_value());
  EXPECT_NEAR(path->length, std::hypot(8.0, 0.5), 1e-12);
  EXPECT_EQ(path->waypoints.size(), 2u);
}

TEST(ShortestFreePath, WrapsACylinderAlongTwoTangentsAndAnArc) {
  World world = testworlds::room();
  const double cylinder_radius = 0.5;
  world.obstacles.push_back(CylinderObstacle{{4.0, 0.0}, cylinder_radius, 1.0});
  const auto path = shortest_free_path(world, {0.0, 0.0}, {8.0, 0.0}, kRadius);
  ASSERT_TRUE(path.has_value());
  // Start and goal 4 m from the centre on opposite sides; the centre keeps ρ = R + r from the cylinder's axis.
  const double rho = cylinder_radius + kRadius;
  const double arc = rho * (std::numbers::pi - 2.0 * std::acos(rho / 4.0));
  const double exact = 2.0 * std::sqrt(16.0 - rho * rho) + arc;
  EXPECT_GE(path->length, exact - 1e-9);
  EXPECT_LE(path->length, exact + kArcExcess * arc + 1e-9);
  expect_collision_free(world, *path, kRadius);
}

TEST(ShortestFreePath, GoesRoundTheEndOfAWallOnAnArcOfTheRobotsRadius) {
  World world = testworlds::room();
  world.walls.push_back({{4.0, -3.0}, {4.0, 1.0}});
  const auto path = shortest_free_path(world, {0.0, 0.0}, {8.0, 0.0}, kRadius);
  ASSERT_TRUE(path.has_value());
  // Symmetric about x = 4: tangent from the start to the circle of radius r round (4, 1), the arc from heading
  // β to −β, the mirrored tangent to the goal.
  const double to_end = std::hypot(4.0, 1.0);
  const double beta = std::atan2(1.0, 4.0) + std::asin(kRadius / to_end);
  const double arc = 2.0 * kRadius * beta;
  const double exact = 2.0 * std::sqrt(to_end * to_end - kRadius * kRadius) + arc;
  EXPECT_GE(path->length, exact - 1e-9);
  EXPECT_LE(path->length, exact + kArcExcess * arc + 1e-9);
  expect_collision_free(world, *path, kRadius);
}

TEST(ShortestFreePath, FollowsTheSideOfABoxBetweenTheArcsRoundItsCorners) {
  World world = testworlds::room();
  world.obstacles.push_back(BoxObstacle{{4.0, 0.0}, {1.0, 0.6}, 0.0, 0.5});
  const auto path = shortest_free_path(world, {0.0, 0.0}, {8.0, 0.0}, kRadius);
  ASSERT_TRUE(path.has_value());
  // Over (or under) the box: tangent to the circle round the corner (3.5, 0.3), 1 m along the grown side, and
  // the mirror image down to the goal.
  const double to_corner = std::hypot(3.5, 0.3);
  const double beta = std::atan2(0.3, 3.5) + std::asin(kRadius / to_corner);
  const double arcs = 2.0 * kRadius * beta;
  const double exact = 2.0 * std::sqrt(to_corner * to_corner - kRadius * kRadius) + arcs + 1.0;
  EXPECT_GE(path->length, exact - 1e-9);
  // The side is followed on the polygon's edge, r·(1/cos(π/32) − 1) further out: a few tenths of a millimetre.
  EXPECT_LE(path->length, exact + kArcExcess * arcs + 1e-3);
  expect_collision_free(world, *path, kRadius);
}

TEST(ShortestFreePath, PassesADoorWiderThanTheRobotAndNotANarrowerOne) {
  const auto room_with_door = [](double half_gap) {
    World world = testworlds::room();
    world.walls.push_back({{4.0, -3.0}, {4.0, -half_gap}});
    world.walls.push_back({{4.0, half_gap}, {4.0, 3.0}});
    return world;
  };
  const auto through_wide = shortest_free_path(room_with_door(0.3), {0.0, 0.0}, {8.0, 0.0}, kRadius);
  ASSERT_TRUE(through_wide.has_value());
  EXPECT_NEAR(through_wide->length, 8.0, 1e-12);
  EXPECT_FALSE(shortest_free_path(room_with_door(0.24), {0.0, 0.0}, {8.0, 0.0}, kRadius).has_value());
}

TEST(ShortestFreePath, ThroughWaypointsJoinsTheShortestPathsBetweenThemInTheirOrder) {
  World world = testworlds::room();
  world.walls.push_back({{4.0, -3.0}, {4.0, -0.3}});
  world.walls.push_back({{4.0, 0.3}, {4.0, 3.0}});
  const std::vector<Eigen::Vector2d> points{{0.0, 0.0}, {2.0, 1.0}, {8.0, 0.0}};
  const auto through = shortest_free_path_through(world, points, kRadius);
  ASSERT_TRUE(through.has_value());
  const auto first = shortest_free_path(world, points[0], points[1], kRadius);
  const auto second = shortest_free_path(world, points[1], points[2], kRadius);
  EXPECT_NEAR(through->length, first->length + second->length, 1e-12);
  EXPECT_GT(second->length, (points[2] - points[1]).norm() + 1e-3);  // round the door's jamb
  EXPECT_EQ(through->waypoints.size(), first->waypoints.size() + second->waypoints.size() - 1);
  EXPECT_EQ(through->waypoints.back(), points.back());
  const std::vector<Eigen::Vector2d> into_the_wall{{0.0, 0.0}, {4.0, 2.0}, {8.0, 0.0}};
  EXPECT_FALSE(shortest_free_path_through(world, into_the_wall, kRadius).has_value());
  const std::vector<Eigen::Vector2d> one{{0.0, 0.0}};
  EXPECT_THROW(shortest_free_path_through(world, one, kRadius), InputError);
}

TEST(ShortestFreePath, IsNothingForAStartTooCloseToAWall) {
  const World world = testworlds::room();
  EXPECT_FALSE(shortest_free_path(world, {-0.8, 0.0}, {8.0, 0.0}, kRadius).has_value());
  EXPECT_FALSE(shortest_free_path(world, {0.0, 0.0}, {8.9, 0.0}, kRadius).has_value());
}

TEST(ShortestFreePath, RejectsABadRadiusAndBadParams) {
  const World world = testworlds::room();
  EXPECT_THROW(shortest_free_path(world, {0.0, 0.0}, {1.0, 0.0}, 0.0), InputError);
  EXPECT_THROW(shortest_free_path(world, {0.0, 0.0}, {1.0, 0.0}, std::nan("")), InputError);
  EXPECT_THROW(shortest_free_path(world, {0.0, std::nan("")}, {1.0, 0.0}, kRadius), InputError);
  try {
    shortest_free_path(world, {0.0, 0.0}, {1.0, 0.0}, kRadius, ShortestPathParams{4});
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "corner_sides");
    EXPECT_THAT(e.what(), HasSubstr("[8, 1024]"));
  }
}

TEST(ShortestFreePath, OnRandomScenariosIsFreeNoShorterThanTheStraightLineAndConvergedInTheCornerSides) {
  GeneratorOptions options;
  options.make_textures = false;
  const int cases = vsnav::testutil::property_cases(20);
  for (int seed = 0; seed < cases; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scenario scenario = generate_scenario(static_cast<std::uint64_t>(seed), options);
    const Eigen::Vector2d start = scenario.robot.start.translation();
    const Eigen::Vector2d goal = scenario.mission.goal.translation();
    const auto path = shortest_free_path(scenario.world, start, goal, scenario.robot.radius);
    ASSERT_TRUE(path.has_value()) << "the generator guarantees a free path (has_free_path)";
    EXPECT_GE(path->length, (goal - start).norm() - 1e-12);
    EXPECT_EQ(path->waypoints.front(), start);
    EXPECT_EQ(path->waypoints.back(), goal);
    expect_collision_free(scenario.world, *path, scenario.robot.radius);
    // Eight times finer corners change the length by less than the coarse polygon's excess.
    const auto fine = shortest_free_path(scenario.world, start, goal, scenario.robot.radius, ShortestPathParams{256});
    ASSERT_TRUE(fine.has_value());
    EXPECT_NEAR(path->length, fine->length, kArcExcess * path->length);
  }
}

}  // namespace
}  // namespace vsnav::sim
