#pragma once
// A batch suite of tests/data/short_mission.yaml with a 12 s timeout, for CLI tests of `vsnav batch`: runs of a
// few seconds each.

#include <filesystem>
#include <fstream>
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

}  // namespace vsnav::testutil
