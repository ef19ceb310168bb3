#include "vsnav/sim/scenario_generator.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "support/random.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/sim/ground_truth.hpp"
#include "vsnav/sim/scenario.hpp"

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
    EXPECT_GE(vsnav::sim::robot_clearance(world, scenario.robot.start.translation(), radius), options.min_clearance);
    EXPECT_GE(vsnav::sim::robot_clearance(world, scenario.mission.goal.translation(), radius), options.min_clearance);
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

// Every number of two scenarios, compared to the last bit (EXPECT_EQ on doubles on purpose: a saved scenario
// must be the one that was generated, or its missions drift apart from the batch's within seconds).
void expect_same_bits(const Scenario& copy, const Scenario& original) {
  EXPECT_EQ(copy.name, original.name);
  const auto& w = copy.world;
  const auto& o = original.world;
  EXPECT_EQ(w.wall_height, o.wall_height);
  EXPECT_EQ(w.texture_seed, o.texture_seed);
  EXPECT_EQ(w.walls, o.walls);
  ASSERT_EQ(w.posters.size(), o.posters.size());
  for (std::size_t i = 0; i < w.posters.size(); ++i) {
    EXPECT_EQ(w.posters[i].id, o.posters[i].id);
    EXPECT_EQ(w.posters[i].image, o.posters[i].image);
    EXPECT_EQ(w.posters[i].width, o.posters[i].width);
    EXPECT_EQ(w.posters[i].height, o.posters[i].height);
    EXPECT_EQ(w.posters[i].center, o.posters[i].center);
    EXPECT_EQ(w.posters[i].facing, o.posters[i].facing);
  }
  ASSERT_EQ(w.obstacles.size(), o.obstacles.size());
  for (std::size_t i = 0; i < w.obstacles.size(); ++i) {
    ASSERT_EQ(w.obstacles[i].index(), o.obstacles[i].index());
    if (const auto* box = std::get_if<vsnav::sim::BoxObstacle>(&w.obstacles[i])) {
      const auto& other = std::get<vsnav::sim::BoxObstacle>(o.obstacles[i]);
      EXPECT_EQ(box->center, other.center);
      EXPECT_EQ(box->size, other.size);
      EXPECT_EQ(box->yaw, other.yaw);
      EXPECT_EQ(box->height, other.height);
    } else {
      const auto& cylinder = std::get<CylinderObstacle>(w.obstacles[i]);
      const auto& other = std::get<CylinderObstacle>(o.obstacles[i]);
      EXPECT_EQ(cylinder.center, other.center);
      EXPECT_EQ(cylinder.radius, other.radius);
      EXPECT_EQ(cylinder.height, other.height);
    }
  }
  const auto same_pose = [](const Pose2& a, const Pose2& b) { return a.x == b.x && a.y == b.y && a.theta == b.theta; };
  EXPECT_TRUE(same_pose(copy.robot.start, original.robot.start));
  EXPECT_EQ(copy.robot.radius, original.robot.radius);
  EXPECT_EQ(copy.robot.limits.max_speed, original.robot.limits.max_speed);
  EXPECT_EQ(copy.robot.limits.max_turn_rate, original.robot.limits.max_turn_rate);
  const auto& camera = copy.sensors.camera;
  const auto& camera0 = original.sensors.camera;
  EXPECT_EQ(camera.hfov, camera0.hfov);
  EXPECT_EQ(camera.rate_hz, camera0.rate_hz);
  EXPECT_EQ(camera.mount.x, camera0.mount.x);
  EXPECT_EQ(camera.mount.z, camera0.mount.z);
  EXPECT_EQ(camera.noise_sigma, camera0.noise_sigma);
  EXPECT_EQ(camera.shutter_time, camera0.shutter_time);
  const auto& laser = copy.sensors.laser;
  const auto& laser0 = original.sensors.laser;
  EXPECT_EQ(laser.fov, laser0.fov);
  EXPECT_EQ(laser.beams, laser0.beams);
  EXPECT_EQ(laser.range_min, laser0.range_min);
  EXPECT_EQ(laser.range_max, laser0.range_max);
  EXPECT_EQ(laser.mount.x, laser0.mount.x);
  EXPECT_EQ(laser.range_sigma, laser0.range_sigma);
  EXPECT_EQ(laser.outlier_rate, laser0.outlier_rate);
  EXPECT_EQ(copy.sensors.odometry.v_sigma, original.sensors.odometry.v_sigma);
  EXPECT_EQ(copy.sensors.odometry.wheel_radius_error, original.sensors.odometry.wheel_radius_error);
  EXPECT_EQ(copy.sensors.odometry.track_width_error, original.sensors.odometry.track_width_error);
  EXPECT_TRUE(same_pose(copy.mission.goal, original.mission.goal));
  EXPECT_EQ(copy.mission.timeout_s, original.mission.timeout_s);
  EXPECT_EQ(copy.mission.goal_tolerance_m, original.mission.goal_tolerance_m);
}

TEST(GenerateScenario, ItsSavedFileReadsBackIntoTheSameScenarioToTheLastBit) {
  const GeneratorOptions options = checks_only();
  for (std::uint64_t seed = 0; seed < static_cast<std::uint64_t>(vsnav::testutil::property_cases(100)); ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    const Scenario scenario = vsnav::sim::generate_scenario(seed, options);
    expect_same_bits(vsnav::sim::parse_scenario(vsnav::sim::scenario_to_yaml(scenario), "."), scenario);
  }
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
  options = GeneratorOptions{};
  options.min_clearance = -0.1;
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
