// Every scenario shipped in scenarios/ loads, and is a fair trial of avoidance with target loss; a route's key views
// each see their poster.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "vsnav/sim/ground_truth.hpp"
#include "vsnav/sim/scenario.hpp"
#include "vsnav/sim/scenario_generator.hpp"
#include "vsnav/sim/simulation.hpp"

namespace {

// A batch suite (`vsnav batch SUITE.yaml`, e.g. faults.yaml) lists scenarios under a top-level `scenarios:` key.
bool is_batch_suite(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << "\n" << in.rdbuf();
  return text.str().find("\nscenarios:") != std::string::npos;
}

std::vector<std::filesystem::path> scenario_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(VSNAV_SCENARIOS_DIR)) {
    if (entry.path().extension() == ".yaml" && !is_batch_suite(entry.path())) {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(ScenarioFiles, TheThesisExperimentIsAmongThem) {
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(VSNAV_SCENARIOS_DIR) / "thesis_experiment.yaml"));
  EXPECT_GE(scenario_files().size(), 6u);
}

TEST(ScenarioFiles, EveryFileLoadsAndIsAFairTrial) {
  for (const auto& file : scenario_files()) {
    SCOPED_TRACE(file.filename().string());
    vsnav::sim::Scenario scenario = vsnav::sim::load_scenario(file);
    scenario.faults = {};  // the world is the trial; the fault files' faults are the fault suite's business
    EXPECT_EQ(scenario.name, file.stem().string());
    if (!scenario.mission.route.empty()) {
      // Each key view's poster wholly in view and unoccluded from its pose, the first one also from the start.
      const vsnav::sim::World& world = scenario.world;
      const vsnav::geometry::PinholeCamera camera = scenario.sensors.camera.pinhole();
      const auto sees = [&](const std::string& landmark, const vsnav::geometry::Pose2& pose) {
        return vsnav::sim::poster_fully_visible(
            world, *world.find_poster(landmark), vsnav::sim::camera_pose_on_robot(pose, scenario.sensors.camera.mount),
            camera);
      };
      for (const vsnav::sim::RouteKeyView& key : scenario.mission.route) {
        EXPECT_TRUE(sees(key.landmark, key.goal)) << key.landmark;
      }
      EXPECT_TRUE(sees(scenario.mission.route.front().landmark, scenario.robot.start));
      continue;
    }
    // Start and goal free, the poster fully in view from both, an obstacle across the way whose detour
    // loses the poster on either side, a free path for the robot.
    EXPECT_THAT(vsnav::sim::scenario_checks(scenario), ::testing::IsEmpty());
    vsnav::sim::Simulation simulation(scenario, 1);
    const auto readings = simulation.step({0.0, 0.0}, 0.0);
    ASSERT_TRUE(readings.image.has_value());
    EXPECT_TRUE(simulation.ground_truth().landmark_fully_visible);
  }
}

}  // namespace
