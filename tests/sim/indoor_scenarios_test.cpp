#include "vsnav/sim/indoor_scenarios.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "vsnav/error.hpp"
#include "vsnav/sim/ground_truth.hpp"

namespace {

using vsnav::sim::generate_indoor_scenario;
using vsnav::sim::indoor_scenario_checks;
using vsnav::sim::IndoorLayout;
using vsnav::sim::IndoorOptions;
using vsnav::sim::Scenario;

IndoorOptions indoor_checks_only() {
  IndoorOptions options;
  options.make_textures = false;
  return options;
}

// [m] the extent of the outer walls (the first polyline) along y.
double outer_width(const Scenario& scenario) {
  const auto& outline = scenario.world.walls.front();
  const auto [low, high] = std::minmax_element(outline.begin(), outline.end(),
                                               [](const auto& a, const auto& b) { return a.y() < b.y(); });
  return high->y() - low->y();
}

TEST(IndoorScenarios, EveryLayoutGivesCheckedScenariosWithTheMarginAtStartAndGoal) {
  for (const IndoorLayout layout : {IndoorLayout::corridor, IndoorLayout::doorway, IndoorLayout::office}) {
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
      SCOPED_TRACE(std::string(to_string(layout)) + " " + std::to_string(seed));
      const Scenario scenario = generate_indoor_scenario(seed, layout, indoor_checks_only());
      EXPECT_TRUE(indoor_scenario_checks(scenario, 0.10).empty());
      EXPECT_GE(vsnav::sim::robot_clearance(scenario.world, scenario.robot.start.translation(), 0.25), 0.10);
      EXPECT_EQ(scenario.name, std::string(to_string(layout)) + "_" + std::to_string(seed));
    }
  }
}

TEST(IndoorScenarios, CorridorsAreOneAndAHalfToTwoAndAHalfMetresWide) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const double width = outer_width(generate_indoor_scenario(seed, IndoorLayout::corridor, indoor_checks_only()));
    EXPECT_GE(width, 1.5);
    EXPECT_LE(width, 2.5);
  }
}

TEST(IndoorScenarios, DoorwaysAreNinetyCentimetresToOnePointTwoMetresWide) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const Scenario scenario = generate_indoor_scenario(seed, IndoorLayout::doorway, indoor_checks_only());
    ASSERT_EQ(scenario.world.walls.size(), 3u);  // the outline and the dividing wall on either side of the door
    const double below = std::max_element(scenario.world.walls[1].begin(), scenario.world.walls[1].end(),
                                          [](const auto& a, const auto& b) { return a.y() < b.y(); })->y();
    const double above = std::min_element(scenario.world.walls[2].begin(), scenario.world.walls[2].end(),
                                          [](const auto& a, const auto& b) { return a.y() < b.y(); })->y();
    const double door = above - below;
    EXPECT_GE(door, 0.9);
    EXPECT_LE(door, 1.2);
  }
}

TEST(IndoorScenarios, TheSameSeedGivesTheSameScenario) {
  for (const IndoorLayout layout : {IndoorLayout::corridor, IndoorLayout::doorway, IndoorLayout::office}) {
    EXPECT_EQ(vsnav::sim::scenario_to_yaml(generate_indoor_scenario(7, layout, indoor_checks_only())),
              vsnav::sim::scenario_to_yaml(generate_indoor_scenario(7, layout, indoor_checks_only())));
  }
}

TEST(IndoorScenarios, AnUnknownLayoutIsAnErrorThatNamesTheKnownOnes) {
  try {
    vsnav::sim::indoor_layout_from_name("hallway");
    FAIL() << "no InputError";
  } catch (const vsnav::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("corridor, doorway, office"), std::string::npos) << error.what();
  }
  EXPECT_EQ(vsnav::sim::indoor_layout_from_name("doorway"), IndoorLayout::doorway);
}

}  // namespace
