// `vsnav experiment` as a user runs it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/run_vsnav.hpp"

namespace {

using ::testing::HasSubstr;
using vsnav::testutil::run_vsnav;

std::filesystem::path fresh_directory(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("vsnav_experiment_cli_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(ExperimentCli, ListNamesEveryExperiment) {
  const auto outcome = run_vsnav("experiment --list");
  EXPECT_EQ(outcome.exit_code, 0);
  EXPECT_THAT(outcome.output, HasSubstr("avoidance-path-following"));
  EXPECT_THAT(outcome.output, HasSubstr("avoidance-potential-field"));
  EXPECT_THAT(outcome.output, HasSubstr("servo-laws"));
}

TEST(ExperimentCli, UnknownNameIsABadInputWithTheKnownNames) {
  const auto outcome = run_vsnav("experiment no-such-figure");
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_THAT(outcome.output, HasSubstr("unknown experiment 'no-such-figure'"));
  EXPECT_THAT(outcome.output, HasSubstr("avoidance-path-following"));
}

TEST(ExperimentCli, MissingNameSaysHowToList) {
  const auto outcome = run_vsnav("experiment");
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_THAT(outcome.output, HasSubstr("vsnav experiment --list"));
}

TEST(ExperimentCli, AvoidanceWritesPlotsCsvAndASummaryPerSwitchingMode) {
  const auto dir = fresh_directory("avoidance");
  const auto outcome = run_vsnav("experiment avoidance-path-following --out '" + dir.string() + "'");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_THAT(outcome.output, HasSubstr("smooth switching: min clearance"));
  for (const char* file : {"avoidance_direct.csv", "avoidance_direct.png", "avoidance_smooth.csv",
                           "avoidance_smooth.png", "summary.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / file)) << file;
  }
  std::ifstream json_file(dir / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(json_file);
  for (const char* mode : {"direct", "smooth"}) {
    SCOPED_TRACE(mode);
    ASSERT_TRUE(summary.contains(mode));
    for (const char* key : {"min_clearance_m", "final_lateral_error_m", "max_abs_omega", "collided"}) {
      EXPECT_TRUE(summary[mode].contains(key)) << key;
    }
    EXPECT_FALSE(summary[mode]["collided"].get<bool>());
  }
  EXPECT_TRUE(summary["smooth"]["targets_met"].get<bool>());
}

TEST(ExperimentCli, ServoLawsWritesOneRecordPerLawAndStart) {
  const auto dir = fresh_directory("servo");
  const auto outcome = run_vsnav("experiment servo-laws --out '" + dir.string() + "'");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_THAT(outcome.output, HasSubstr("goal-reaching targets"));
  for (const char* file : {"servo_trajectories.csv", "servo_final_errors.csv", "servo_trajectories.png",
                           "servo_final_errors.png", "summary.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / file)) << file;
  }
  std::ifstream json_file(dir / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(json_file);
  ASSERT_EQ(summary["records"].size(), 10u * 27u * 2u);  // laws × starts × (exact, noisy)
  for (const char* key : {"law", "start", "final_position_error_m", "final_heading_error_deg"}) {
    EXPECT_TRUE(summary["records"][0].contains(key)) << key;
  }
  EXPECT_TRUE(summary["goal_reaching"]["targets_met"].get<bool>());
}

TEST(ExperimentCli, UnwritableOutputDirectoryIsABadInput) {
  const auto dir = fresh_directory("blocked");
  std::ofstream(dir.string()) << "a file where the directory should be";
  const auto outcome = run_vsnav("experiment avoidance-potential-field --out '" + dir.string() + "'");
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_THAT(outcome.output, HasSubstr("cannot create output directory"));
  std::filesystem::remove(dir);
}

}  // namespace
