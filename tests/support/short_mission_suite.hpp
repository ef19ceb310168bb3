#pragma once
// A batch suite of tests/data/short_mission.yaml with a 12 s timeout, for CLI tests of `vsnav batch`: runs of a
// few seconds each.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace vsnav::testutil {

/// Writes `directory`/short.yaml (the short mission, timeout 12 s) and `directory`/suite.yaml running it with
/// `seeds` (a YAML list, e.g. "[0, 1]") and `methods` (e.g. "[full, no-avoidance]").
inline void write_short_mission_suite(const std::filesystem::path& directory, const std::string& test_data_dir,
                                      const std::string& seeds, const std::string& methods) {
  std::ifstream in(test_data_dir + "/short_mission.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string scenario = text.str();
  scenario.replace(scenario.find("timeout_s: 40"), 13, "timeout_s: 12");
  std::ofstream(directory / "short.yaml") << scenario;
  std::ofstream(directory / "suite.yaml") << "scenarios:\n  - file: short.yaml\n    seeds: " << seeds
                                           << "\nmethods: " << methods << "\n";
}

/// A metrics.json or summary.json as JSON.
inline nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

/// A run's metrics, or a summary's runs, without the one thing that depends on the machine's load: the
/// real-time factor.
inline nlohmann::json without_timing(nlohmann::json metrics) {
  if (metrics.contains("runs")) {
    for (auto& run : metrics["runs"]) {
      if (!run["metrics"].is_null()) {
        run["metrics"].erase("real_time_factor");
      }
    }
  } else {
    metrics.erase("real_time_factor");
  }
  return metrics;
}

/// A fresh folder per test (named after its suite and test: ctest -j runs them side by side), removed after it.
class BatchFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo& test = *::testing::UnitTest::GetInstance()->current_test_info();
    directory_ = std::filesystem::temp_directory_path() /
                 ("vsnav_" + std::string(test.test_suite_name()) + "_" + test.name());
    std::filesystem::remove_all(directory_);
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }

  /// `name` in the folder, quoted for run_vsnav's command line.
  std::string path(const std::string& name) const { return "'" + (directory_ / name).string() + "'"; }

  std::filesystem::path directory_;
};

}  // namespace vsnav::testutil
