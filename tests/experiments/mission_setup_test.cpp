#include "vsnav/experiments/mission_setup.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "vsnav/error.hpp"

namespace vsnav::experiments {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kShortMission = std::filesystem::path(VSNAV_TEST_DATA_DIR) / "short_mission.yaml";

std::string config_error_key(const std::vector<std::string>& settings) {
  try {
    load_mission_setup(kShortMission, settings);
  } catch (const ConfigError& e) {
    return e.key_path();
  }
  return "(no error)";
}

TEST(MissionSetup, AppliesTheSettingsToTheScenario) {
  const std::vector<std::string> settings{"mission.timeout_s=20", "robot.start.x=0.7"};
  const MissionSetup setup = load_mission_setup(kShortMission, settings);
  EXPECT_EQ(setup.scenario.mission.timeout_s, 20.0);
  EXPECT_EQ(setup.scenario.robot.start.x, 0.7);
  EXPECT_EQ(setup.scenario.name, "short_mission");
  EXPECT_EQ(setup.method, "full");
}

TEST(MissionSetup, AKeyOutsideTheScenarioSectionsIsANavigatorParameter) {
  const std::vector<std::string> settings{"avoidance.linear_velocity=0.15", "motion=odometry"};
  const MissionSetup setup = load_mission_setup(kShortMission, settings);
  EXPECT_EQ(setup.config.avoidance.linear_velocity, 0.15);
  EXPECT_EQ(config_error_key({"motion=stereo-please"}), "navigator.motion");
  EXPECT_EQ(config_error_key({"avoidance.bogus=1"}), "navigator.avoidance.bogus");
}

TEST(MissionSetup, TheConfigFileComesAfterTheScenariosSectionAndTheMethodLast) {
  const auto file = std::filesystem::temp_directory_path() / "vsnav_mission_setup_test.yaml";
  std::ofstream(file) << "avoidance: {linear_velocity: 0.18}\n";
  const std::vector<std::string> settings{"navigator.avoidance.linear_velocity=0.15"};
  const MissionSetup setup = load_mission_setup(kShortMission, settings, file, "no-avoidance");
  std::filesystem::remove(file);
  EXPECT_EQ(setup.config.avoidance.linear_velocity, 0.18);
  EXPECT_FALSE(setup.config.avoidance.enabled);
  EXPECT_EQ(setup.method, "no-avoidance");
}

TEST(MissionSetup, AnErrorNamesTheFileAndTheSettings) {
  try {
    load_mission_setup(kShortMission, std::vector<std::string>{"robot.radius=-1"});
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "robot.radius");
    EXPECT_THAT(e.what(), HasSubstr("short_mission.yaml with the --set changes"));
  }
}

TEST(MissionSetup, AnUnknownMethodListsTheKnownOnes) {
  try {
    load_mission_setup(kShortMission, {}, std::nullopt, "teleport");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("full, no-avoidance, no-loss-handling, straight-line, potential-field"));
  }
  EXPECT_THROW(load_mission_setup("no_such_file.yaml"), InputError);
}

}  // namespace
}  // namespace vsnav::experiments
