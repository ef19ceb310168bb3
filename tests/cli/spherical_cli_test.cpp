// `vsnav experiment spherical-...` as a user runs them.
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
  const auto dir = std::filesystem::temp_directory_path() / ("vsnav_spherical_cli_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(SphericalCli, ListNamesTheThreeSphericalExperiments) {
  const auto outcome = run_vsnav("experiment --list");
  EXPECT_EQ(outcome.exit_code, 0);
  for (const char* name : {"spherical-appendix-c", "spherical-laws", "spherical-switching"}) {
    EXPECT_THAT(outcome.output, HasSubstr(name));
  }
}

TEST(SphericalCli, SwitchingRunsTheThesisAndOneHundredRandomStarts) {
  const auto dir = fresh_directory("switching");
  const auto outcome = run_vsnav("experiment spherical-switching --out '" + dir.string() + "'");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_THAT(outcome.output, HasSubstr("switching scheme from 104 starts (2 cm / 1 deg): PASS"));
  EXPECT_THAT(outcome.output, HasSubstr("targets: all met"));
  std::ifstream json_file(dir / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(json_file);
  ASSERT_EQ(summary["records"].size(), 104u);
  for (const char* key : {"start", "final_position_error_m", "final_heading_error_deg"}) {
    EXPECT_TRUE(summary["records"][0].contains(key)) << key;
  }
}

TEST(SphericalCli, AppendixCPrintsAVerdictPerCase) {
  const auto dir = fresh_directory("appendix_c");
  const auto outcome = run_vsnav("experiment spherical-appendix-c --out '" + dir.string() + "'");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_THAT(outcome.output, HasSubstr("pure-z-translation: reproduced"));
  EXPECT_TRUE(std::filesystem::exists(dir / "pure-z-rotation.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "summary.json"));
}

}  // namespace
