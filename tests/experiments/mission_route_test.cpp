// The route of a scenario's mission.route as the simulator renders it (scenarios/route_two_rooms.yaml).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "vsnav/error.hpp"
#include "vsnav/experiments/mission.hpp"
#include "vsnav/navigation/navigator_config.hpp"
#include "vsnav/sim/ground_truth.hpp"
#include "vsnav/sim/scenario.hpp"
#include "vsnav/sim/simulation.hpp"

namespace {

using vsnav::ConfigError;
using vsnav::geometry::Pose2;
using vsnav::navigation::Route;

vsnav::sim::Scenario two_rooms() {
  return vsnav::sim::load_scenario(std::string(VSNAV_SCENARIOS_DIR) + "/route_two_rooms.yaml");
}

TEST(MissionRoute, EachKeyViewIsTheViewFromItsPoseWithItsPostersCornersAndThePoseFromTheOneBefore) {
  const vsnav::sim::Scenario scenario = two_rooms();
  const vsnav::sim::Simulation simulation(scenario, 1);
  const Route route = vsnav::experiments::mission_route(simulation);
  vsnav::navigation::validate(route);
  ASSERT_EQ(route.key_views.size(), 2u);
  const std::vector<Pose2> poses = vsnav::navigation::key_view_poses(route);
  for (std::size_t i = 0; i < 2; ++i) {
    const vsnav::sim::RouteKeyView& key = scenario.mission.route[i];
    EXPECT_EQ(route.key_views[i].landmark, key.landmark);
    // Composed from the start, the taught poses come back to the key views' poses.
    const Pose2 world_T_key = scenario.robot.start * poses[i];
    EXPECT_NEAR(world_T_key.x, key.goal.x, 1e-12) << i;
    EXPECT_NEAR(world_T_key.y, key.goal.y, 1e-12) << i;
    EXPECT_NEAR(world_T_key.theta, key.goal.theta, 1e-12) << i;
    const vsnav::sim::Poster& poster = *scenario.world.find_poster(key.landmark);
    const auto corners = vsnav::sim::poster_corners_in_image(
        poster, vsnav::sim::camera_pose_on_robot(key.goal, scenario.sensors.camera.mount),
        scenario.sensors.camera.pinhole());
    for (std::size_t c = 0; c < 4; ++c) {
      ASSERT_TRUE(corners[c].has_value());
      EXPECT_NEAR((route.key_views[i].reference_corners[c] - *corners[c]).norm(), 0.0, 1e-12) << i << " " << c;
    }
    EXPECT_EQ(route.key_views[i].reference_image.cols, scenario.sensors.camera.width);
    ASSERT_TRUE(route.key_views[i].landmark_size.has_value());
    EXPECT_NEAR(route.key_views[i].landmark_size->x(), poster.width, 1e-12);
  }
  EXPECT_GT(cv::norm(route.key_views[0].reference_image, route.key_views[1].reference_image, cv::NORM_L1), 0.0);
}

TEST(MissionRoute, AKeyViewThatDoesNotSeeItsPosterNamesItsGoal) {
  vsnav::sim::Scenario scenario = two_rooms();
  scenario.mission.route[0].goal.theta += 1.5;  // turned away from the sign
  try {
    vsnav::experiments::mission_route(vsnav::sim::Simulation(scenario, 1));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "mission.route[0].goal");
    EXPECT_THAT(e.what(), testing::HasSubstr("'sign' is not wholly in view"));
  }
}

TEST(MissionRoute, AMissionToOneGoalHasNoRoute) {
  vsnav::sim::Scenario scenario = two_rooms();
  scenario.mission.route.clear();
  EXPECT_TRUE(vsnav::experiments::mission_route(vsnav::sim::Simulation(scenario, 1)).key_views.empty());
}

}  // namespace
