#include "vsnav/experiments/mission_setup.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "vsnav/error.hpp"
#include "vsnav/experiments/mission.hpp"
#include "vsnav/experiments/mission_recorder.hpp"
#include "vsnav/report/trajectory_csv.hpp"
#include "vsnav/sim/scenario_generator.hpp"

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
    EXPECT_THAT(e.what(), HasSubstr("full, no-avoidance, no-loss-handling, straight-line, potential-field, stop-at-each-key"));
  }
  EXPECT_THROW(load_mission_setup("no_such_file.yaml"), InputError);
}


struct RecordedRun {
  std::string trajectory;          // trajectory.csv's text (9 significant digits)
  report::MissionMetrics metrics;  // to the last bit
};

// The run of `setup` with seed `seed`, its trajectory.csv written to `file`.
RecordedRun record_run(const MissionSetup& setup, std::uint64_t seed, const std::filesystem::path& file) {
  MissionRecorder recorder(setup.scenario, {});
  const MissionOutcome outcome = run_mission(
      setup.scenario, seed, setup.config,
      [&](const navigation::TickReport& tick, const sim::GroundTruth& truth, const navigation::SensorFrame& frame) {
        recorder.observe(tick, truth, frame);
      });
  {
    report::TrajectoryCsvWriter csv(file);
    for (const report::MissionTick& tick : recorder.ticks()) {
      csv.write(tick);
    }
  }
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return {text.str(), recorder.finish(outcome, seed, setup.method)};
}

// Two runs that must be one: the same trajectory.csv and the same numbers to the last bit (EXPECT_EQ on doubles
// on purpose). The 9 digits of trajectory.csv catch a different seed stream, default or texture within seconds;
// the exact metrics also catch the last bits of a geometry read back differently (the shortest path is computed
// on the map alone).
void expect_same_run(const RecordedRun& a, const RecordedRun& b) {
  EXPECT_GT(std::count(a.trajectory.begin(), a.trajectory.end(), '\n'), 40);
  EXPECT_EQ(a.trajectory, b.trajectory);
  EXPECT_EQ(a.metrics.path_length_m, b.metrics.path_length_m);
  EXPECT_EQ(a.metrics.shortest_path_m, b.metrics.shortest_path_m);
  EXPECT_EQ(a.metrics.min_clearance_m, b.metrics.min_clearance_m);
  EXPECT_EQ(a.metrics.final_position_error_m, b.metrics.final_position_error_m);
  EXPECT_EQ(a.metrics.final_heading_error_deg, b.metrics.final_heading_error_deg);
}

class RandomRunReproduction : public ::testing::Test {
 protected:
  void SetUp() override {
    // One folder per test and process: ctest -j runs this suite's tests side by side.
    const std::string test_name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    directory_ = std::filesystem::temp_directory_path() /
                 ("vsnav_random_run_reproduction_" + test_name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(directory_);
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }
  std::filesystem::path directory_;
};

// A researcher who sees a batch run fail saves its scenario (`vsnav world --random N --save-scenario F`) and
// runs it (`vsnav run F --seed N`): it must be the batch's run, byte for byte. Random 7, 8 and 54 were not
// (their final errors differed in the 11th digit: the laser's default field of view was not the 240° its file
// says, numbers were written with 15 digits); 5 and 9 have angles that no `_deg` value held exactly. 4 s of
// each (60 ticks: detection, servoing, the way to the first obstacle) keep the test short.
TEST_F(RandomRunReproduction, TheBatchRunAndTheRunOfItsSavedScenarioWriteTheSameTrajectory) {
  for (const std::uint64_t seed : {7, 8, 54, 5, 9}) {
    SCOPED_TRACE(::testing::Message() << "random " << seed);
    BatchRun run;
    run.random_scenario = seed;
    run.seed = seed;
    run.method = "full";
    MissionSetup batch = batch_run_setup(run);
    const std::filesystem::path file = directory_ / ("random_" + std::to_string(seed) + ".yaml");
    sim::save_scenario(sim::generate_scenario(seed), file);
    MissionSetup saved = load_mission_setup(file);
    batch.scenario.mission.timeout_s = saved.scenario.mission.timeout_s = 4.0;
    expect_same_run(record_run(batch, run.seed, directory_ / "batch.csv"),
                    record_run(saved, run.seed, directory_ / "saved.csv"));
  }
}

TEST_F(RandomRunReproduction, TheBatchSettingsAreThoseOfVsnavRunOnTheSavedScenario) {
  const std::vector<std::string> settings{"mission.timeout_s=3", "avoidance.d0=0.65"};
  BatchRun run;
  run.random_scenario = 8;
  run.seed = 8;
  run.method = "straight-line";
  const MissionSetup batch = batch_run_setup(run, settings);
  EXPECT_EQ(batch.scenario.mission.timeout_s, 3.0);
  EXPECT_EQ(batch.config.avoidance.envelopes.d0, 0.65);
  EXPECT_EQ(batch.method, "straight-line");
  const std::filesystem::path file = directory_ / "random_8.yaml";
  sim::save_scenario(sim::generate_scenario(8), file);
  const MissionSetup saved = load_mission_setup(file, settings, std::nullopt, "straight-line");
  expect_same_run(record_run(batch, run.seed, directory_ / "batch.csv"),
                  record_run(saved, run.seed, directory_ / "saved.csv"));
}

TEST_F(RandomRunReproduction, ABadSettingNamesTheKeyAndTheRandomScenario) {
  BatchRun run;
  run.random_scenario = 2;
  run.method = "full";
  try {
    batch_run_setup(run, std::vector<std::string>{"avoidance.d0=-1"});
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "navigator.avoidance.d0");
    EXPECT_THAT(e.what(), HasSubstr("random scenario 2 with the --set changes"));
  }
}

}  // namespace
}  // namespace vsnav::experiments
