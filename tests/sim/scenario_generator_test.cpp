#include "vsnav/sim/scenario_generator.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "support/random.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/sim/ground_truth.hpp"

namespace {

using ::testing::Contains;
using ::testing::HasSubstr;
using vsnav::geometry::Pose2;
using vsnav::sim::CylinderObstacle;
using vsnav::sim::GeneratorOptions;
using vsnav::sim::Scenario;

GeneratorOptions checks_only() {
  GeneratorOptions options;
  options.make_textures = false;
  return options;
}

TEST(GenerateScenario, GivesValidWorldsForAThousandSeeds) {
  const GeneratorOptions options = checks_only();
  const auto camera = options.sensors.camera.pinhole();
  for (std::uint64_t seed = 0; seed < static_cast<std::uint64_t>(vsnav::testutil::property_cases(1000)); ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    const Scenario scenario = vsnav::sim::generate_scenario(seed, options);
    ASSERT_NO_THROW(vsnav::sim::validate_scenario(scenario));
    const auto& world = scenario.world;
    const double radius = scenario.robot.radius;
    EXPECT_GT(vsnav::sim::robot_clearance(world, scenario.robot.start.translation(), radius), 0.0);
    EXPECT_GT(vsnav::sim::robot_clearance(world, scenario.mission.goal.translation(), radius), 0.0);
    const double distance = (scenario.robot.start.translation() - scenario.mission.goal.translation()).norm();
    EXPECT_GE(distance, 3.0);
    EXPECT_LE(distance, 8.0);
    EXPECT_GE(world.obstacles.size(), 1u);
    EXPECT_LE(world.obstacles.size(), 3u);
    const auto& poster = world.posters.at(0);
    const auto& mount = scenario.sensors.camera.mount;
    EXPECT_TRUE(vsnav::sim::poster_fully_visible(
        world, poster, vsnav::sim::camera_pose_on_robot(scenario.mission.goal, mount), camera));
    EXPECT_TRUE(vsnav::sim::poster_fully_visible(
        world, poster, vsnav::sim::camera_pose_on_robot(scenario.robot.start, mount), camera));
    EXPECT_THAT(vsnav::sim::scenario_checks(scenario), ::testing::IsEmpty());
  }
}

TEST(GenerateScenario, SameSeedGivesTheSameScenario) {
  const Scenario a = vsnav::sim::generate_scenario(42, checks_only());
  const Scenario b = vsnav::sim::generate_scenario(42, checks_only());
  const Scenario c = vsnav::sim::generate_scenario(43, checks_only());
  EXPECT_EQ(a.robot.start.x, b.robot.start.x);
  EXPECT_EQ(a.mission.goal.theta, b.mission.goal.theta);
  EXPECT_EQ(a.world.walls, b.world.walls);
  EXPECT_EQ(a.world.obstacles.size(), b.world.obstacles.size());
  EXPECT_NE(a.robot.start.x, c.robot.start.x);
}

TEST(GenerateScenario, MakesAProceduralPosterTexture) {
  const Scenario scenario = vsnav::sim::generate_scenario(3);
  ASSERT_FALSE(scenario.world.posters.at(0).texture.empty());
  EXPECT_EQ(scenario.world.posters[0].image, "procedural:3");
}

TEST(GenerateScenario, RejectsBadOptions) {
  GeneratorOptions options;
  options.obstacles_min = 0;
  EXPECT_THROW(vsnav::sim::generate_scenario(1, options), vsnav::InputError);
}

// A hand-made trial: a 10 m room, poster at x = 9 facing −x, start (0, 0), goal (6.8, 0) (from where the
// camera's 46.8° vertical field of view holds the whole poster).
Scenario hand_made(const vsnav::sim::Obstacle& obstacle) {
  Scenario scenario;
  scenario.world.walls = {{{-1.0, -3.0}, {9.0, -3.0}, {9.0, 3.0}, {-1.0, 3.0}, {-1.0, -3.0}}};
  vsnav::sim::Poster poster;
  poster.id = "goal";
  poster.center = {9.0, 0.0, 1.25};
  poster.facing = vsnav::geometry::pi;
  scenario.world.posters.push_back(poster);
  scenario.world.obstacles.emplace_back(obstacle);
  scenario.mission.goal = {6.8, 0.0, 0.0};
  return scenario;
}

TEST(ScenarioChecks, AcceptsACylinderAcrossTheWay) {
  EXPECT_THAT(vsnav::sim::scenario_checks(hand_made(CylinderObstacle{{4.0, 0.0}, 0.4, 0.6})), ::testing::IsEmpty());
}

TEST(ScenarioChecks, ReportsAnObstacleBesideTheWay) {
  const auto problems = vsnav::sim::scenario_checks(hand_made(CylinderObstacle{{4.0, 2.0}, 0.4, 0.6}));
  EXPECT_THAT(problems, Contains(HasSubstr("no obstacle lies across the straight way")));
}

TEST(ScenarioChecks, ReportsAnObstacleThatDoesNotForceTheLossOfView) {
  // An obstacle grazing the way on its left: the robot meets its contour at 37° and, going round it
  // counter-clockwise (below it), turns by 53° at most, which a 150° camera follows without losing the poster.
  Scenario scenario = hand_made(CylinderObstacle{{5.0, 0.45}, 0.25, 0.6});
  scenario.sensors.camera.hfov = vsnav::geometry::deg_to_rad(150.0);
  const auto problems = vsnav::sim::scenario_checks(scenario);
  EXPECT_THAT(problems, Contains(HasSubstr("counter-clockwise never takes the landmark out of the field of view")));
  // With the thesis camera (60°) the same detour loses it.
  EXPECT_THAT(vsnav::sim::scenario_checks(hand_made(CylinderObstacle{{5.0, 0.45}, 0.25, 0.6})), ::testing::IsEmpty());
}

TEST(ScenarioChecks, ReportsABlockedRoom) {
  vsnav::sim::BoxObstacle wall_to_wall;
  wall_to_wall.center = {4.0, 0.0};
  wall_to_wall.size = {0.3, 6.0};
  wall_to_wall.height = 0.6;
  EXPECT_THAT(vsnav::sim::scenario_checks(hand_made(wall_to_wall)), Contains(HasSubstr("no collision-free path")));
}

TEST(DetourPoses, GoRoundACylinderAtTheClearanceUntilParallelToTheWay) {
  const CylinderObstacle cylinder{{4.0, 0.0}, 0.5, 1.0};
  const auto poses = vsnav::sim::detour_poses(cylinder, {0.0, 0.0}, {8.0, 0.0}, 0.3, true);
  ASSERT_FALSE(poses.empty());
  EXPECT_NEAR(poses.front().x, 3.2, 1e-3);  // meets the 0.8 m contour head-on
  for (const Pose2& pose : poses) {
    EXPECT_NEAR((Eigen::Vector2d(pose.x, pose.y) - cylinder.center).norm(), 0.8, 1e-3);
  }
  // Counter-clockwise from the front, the robot turns right first and ends at the side, heading +x.
  EXPECT_NEAR(poses.front().theta, -0.5 * vsnav::geometry::pi, 0.05);
  EXPECT_NEAR(poses.back().y, -0.8, 0.01);
  EXPECT_NEAR(poses.back().theta, 0.0, vsnav::geometry::deg_to_rad(3.0));
}

TEST(HasFreePath, FindsTheWayRoundAndNotThroughAGapTooNarrow) {
  vsnav::sim::World world;
  world.walls = {{{0.0, -2.0}, {6.0, -2.0}, {6.0, 2.0}, {0.0, 2.0}, {0.0, -2.0}}};
  vsnav::sim::BoxObstacle box;
  box.center = {3.0, -0.3};
  box.size = {0.4, 3.2};  // from y = −1.9 to 1.3: a 0.7 m gap at the top, 0.1 m at the bottom
  world.obstacles.emplace_back(box);
  EXPECT_TRUE(vsnav::sim::has_free_path(world, {1.0, 0.0}, {5.0, 0.0}, 0.25));
  EXPECT_FALSE(vsnav::sim::has_free_path(world, {1.0, 0.0}, {5.0, 0.0}, 0.36));
}

}  // namespace
