#include "vsnav/sim/route_scenarios.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "vsnav/sim/camera_renderer.hpp"
#include "vsnav/sim/ground_truth.hpp"
#include "vsnav/sim/scenario.hpp"
#include "vsnav/sim/shortest_path.hpp"

namespace {

using vsnav::sim::generate_route_scenario;
using vsnav::sim::IndoorOptions;
using vsnav::sim::Scenario;

IndoorOptions route_checks_only() {
  IndoorOptions options;
  options.make_textures = false;
  return options;
}

constexpr std::uint64_t kRouteSeeds = 30;

// [1] rooms of a route: the outline, then the two pieces of each wall between two rooms.
std::size_t route_rooms(const Scenario& scenario) { return (scenario.world.walls.size() - 1) / 2 + 1; }

TEST(RouteScenarios, EverySeedGivesACheckedRouteOfThreeToSixKeyViewsThroughTwoToFourRooms) {
  for (std::uint64_t seed = 0; seed < kRouteSeeds; ++seed) {
    SCOPED_TRACE(seed);
    const Scenario scenario = generate_route_scenario(seed, route_checks_only());
    EXPECT_NO_THROW(vsnav::sim::validate_scenario(scenario));
    EXPECT_TRUE(vsnav::sim::route_scenario_checks(scenario, 0.10).empty());
    EXPECT_EQ(scenario.name, "route_" + std::to_string(seed));
    EXPECT_GE(route_rooms(scenario), 2u);
    EXPECT_LE(route_rooms(scenario), 4u);
    const auto& route = scenario.mission.route;
    EXPECT_GE(route.size(), std::max<std::size_t>(3, route_rooms(scenario)));
    EXPECT_LE(route.size(), std::min<std::size_t>(6, 2 * route_rooms(scenario)));
    EXPECT_EQ(route.back().landmark, "goal");
    EXPECT_EQ(scenario.mission.landmark, "goal");
    EXPECT_EQ(scenario.mission.goal.translation(), route.back().goal.translation());
    EXPECT_EQ(scenario.world.posters.size(), route.size());  // one poster per key view
    EXPECT_GE(scenario.world.obstacles.size(), 1u);
    EXPECT_LE(scenario.world.obstacles.size(), 3 * route_rooms(scenario));
    EXPECT_NE(scenario.navigator_yaml.find("known-target"), std::string::npos);
    EXPECT_NE(scenario.navigator_yaml.find("forward_speed: 0.2"), std::string::npos);  // re-acquisition on an arc
  }
}

TEST(RouteScenarios, TheSameSeedGivesTheSameRoute) {
  for (const std::uint64_t seed : {3u, 17u}) {
    EXPECT_EQ(vsnav::sim::scenario_to_yaml(generate_route_scenario(seed, route_checks_only())),
              vsnav::sim::scenario_to_yaml(generate_route_scenario(seed, route_checks_only())));
  }
  EXPECT_NE(vsnav::sim::scenario_to_yaml(generate_route_scenario(3, route_checks_only())),
            vsnav::sim::scenario_to_yaml(generate_route_scenario(4, route_checks_only())));
}

TEST(RouteScenarios, TheStraightWaysBetweenKeyViewsGoThroughTheDoorsAndObstaclesStandOnThem) {
  for (std::uint64_t seed = 0; seed < kRouteSeeds; ++seed) {
    SCOPED_TRACE(seed);
    Scenario scenario = generate_route_scenario(seed, route_checks_only());
    const double body = scenario.robot.radius + 0.10;
    std::vector<Eigen::Vector2d> ways{scenario.robot.start.translation()};
    for (const auto& key : scenario.mission.route) {
      ways.push_back(key.goal.translation());
    }
    const std::vector<vsnav::sim::Obstacle> obstacles = scenario.world.obstacles;
    scenario.world.obstacles.clear();
    double blocked = 0.0;  // [m] the least clearance of an obstacle from the nearest straight way
    for (const vsnav::sim::Obstacle& obstacle : obstacles) {
      vsnav::sim::World alone = scenario.world;
      alone.walls.clear();
      alone.obstacles = {obstacle};
      double nearest = 1e9;
      for (std::size_t i = 0; i + 1 < ways.size(); ++i) {
        nearest = std::min(nearest, vsnav::sim::segment_clearance(alone, ways[i], ways[i + 1]));
      }
      blocked = std::max(blocked, nearest);
    }
    for (std::size_t i = 0; i + 1 < ways.size(); ++i) {
      EXPECT_GE(vsnav::sim::segment_clearance(scenario.world, ways[i], ways[i + 1]), body) << "way " << i;
    }
    EXPECT_LE(blocked, 0.15 + 1e-9);  // every obstacle within 0.15 m of a straight way: it is in the way
  }
}

}  // namespace
