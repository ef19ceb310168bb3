// Every scenario shipped in scenarios/ loads, and is a fair trial of avoidance with target loss.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "vsnav/sim/scenario.hpp"
#include "vsnav/sim/scenario_generator.hpp"
#include "vsnav/sim/simulation.hpp"

namespace {

std::vector<std::filesystem::path> scenario_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(VSNAV_SCENARIOS_DIR)) {
    if (entry.path().extension() == ".yaml") {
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
    const vsnav::sim::Scenario scenario = vsnav::sim::load_scenario(file);
    EXPECT_EQ(scenario.name, file.stem().string());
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
