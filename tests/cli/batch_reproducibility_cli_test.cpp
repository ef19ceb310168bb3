// `vsnav batch` gives the same runs however it is run (issue #10 items 3 and 4): each run's trajectory.csv is the
// same byte for byte with --jobs 1 and --jobs 2 (the missions beside each other on two threads share nothing), and
// a fault suite stopped by SIGINT and resumed ends with the summary and trajectories of one that ran through.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "support/interrupt_vsnav.hpp"
#include "support/run_vsnav.hpp"
#include "support/short_mission_suite.hpp"

namespace {

using vsnav::testutil::read_json;
using vsnav::testutil::run_vsnav;
using vsnav::testutil::without_timing;

std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

// The run folders (runs/ID/) a batch wrote with --run-outputs, by name.
std::vector<std::string> run_folders(const std::filesystem::path& out) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(out / "runs")) {
    if (entry.is_directory()) {
      names.push_back(entry.path().filename().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

class BatchReproducibility : public vsnav::testutil::BatchFolderTest {
 protected:
  // Every run of batch `a` and batch `b` wrote the same trajectory.csv, byte for byte, and the same metrics.
  void expect_same_runs(const std::filesystem::path& a, const std::filesystem::path& b, std::size_t runs) {
    const std::vector<std::string> names = run_folders(a);
    ASSERT_EQ(names.size(), runs);
    EXPECT_EQ(run_folders(b), names);
    for (const std::string& name : names) {
      SCOPED_TRACE(name);
      const std::string trajectory = read_bytes(a / "runs" / name / "trajectory.csv");
      EXPECT_GT(std::count(trajectory.begin(), trajectory.end(), '\n'), 100);  // a mission, not a header
      EXPECT_TRUE(trajectory == read_bytes(b / "runs" / name / "trajectory.csv")) << "trajectory.csv differs";
      EXPECT_EQ(without_timing(read_json(b / "runs" / name / "metrics.json")),
                without_timing(read_json(a / "runs" / name / "metrics.json")));
      EXPECT_TRUE(std::filesystem::is_regular_file(a / "runs" / name / "map.png"));
    }
    EXPECT_EQ(without_timing(read_json(b / "summary.json")), without_timing(read_json(a / "summary.json")));
  }

};

TEST_F(BatchReproducibility, EveryRunWritesTheSameTrajectoryWithOneJobAndWithTwo) {
  vsnav::testutil::write_short_mission_suite(directory_, VSNAV_TEST_DATA_DIR, "[0, 1, 2]", "[full]");
  const std::string batch = "batch " + path("suite.yaml") + " --run-outputs --quiet";
  const auto one = run_vsnav(batch + " --jobs 1 --out " + path("one"));
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const auto two = run_vsnav(batch + " --jobs 2 --out " + path("two"));
  ASSERT_EQ(two.exit_code, 0) << two.output;
  expect_same_runs(directory_ / "one", directory_ / "two", 3);
}

// A small fault suite: the short mission under a frozen laser, a person stepping in and a laser dropout.
void write_fault_suite(const std::filesystem::path& directory) {
  vsnav::testutil::write_short_mission_suite(directory, VSNAV_TEST_DATA_DIR, "[0]", "[full]");
  const std::string scenario = read_bytes(directory / "short.yaml");
  const std::vector<std::pair<std::string, std::string>> faults{
      {"frozen", "  laser_frozen: {start_s: 2.0, end_s: 3.0}\n"},
      {"person", "  person: {at_s: 1.5, leave_s: 4.0, distance: 1.0}\n"},
      {"dropout", "  laser_dropout: {start_s: 1.0, end_s: 2.0}\n"},
  };
  std::ofstream suite(directory / "faults.yaml");
  suite << "scenarios:\n";
  for (const auto& [name, fault] : faults) {
    std::ofstream(directory / (name + ".yaml")) << scenario << "faults:\n" << fault;
    suite << "  - file: " << name << ".yaml\n    seeds: [0]\n";
  }
  suite << "methods: [full]\n";
}

TEST_F(BatchReproducibility, AFaultSuiteStoppedBySigintAndResumedEndsAsOneThatRanThrough) {
  write_fault_suite(directory_);
  const std::string suite = (directory_ / "faults.yaml").string();
  const std::filesystem::path stopped = directory_ / "stopped";
  const auto one_run_done = [&] {
    if (!std::filesystem::is_directory(stopped / "runs")) {
      return false;
    }
    for (const auto& entry : std::filesystem::directory_iterator(stopped / "runs")) {
      if (entry.path().extension() == ".json") {
        return true;
      }
    }
    return false;
  };
  const int exit_code = vsnav::testutil::interrupt_vsnav(
      {"batch", suite, "--out", stopped.string(), "--jobs", "1", "--run-outputs", "--quiet"}, directory_ / "log.txt",
      one_run_done, SIGINT);
  EXPECT_EQ(exit_code, 130);
  const int done = read_json(stopped / "summary.json")["runs_here"].get<int>();
  EXPECT_GE(done, 1);
  EXPECT_LT(done, 3);  // stopped part way

  const auto resumed = run_vsnav("batch '" + suite + "' --out '" + stopped.string() + "' --jobs 1 --run-outputs --resume --quiet");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  const auto through = run_vsnav("batch '" + suite + "' --out " + path("through") + " --jobs 1 --run-outputs --quiet");
  ASSERT_EQ(through.exit_code, 0) << through.output;
  expect_same_runs(directory_ / "through", stopped, 3);
  const nlohmann::json summary = read_json(stopped / "summary.json");
  EXPECT_EQ(summary["methods"][0]["collisions"].get<int>(), 0);
  EXPECT_EQ(summary["methods"][0]["crashes"].get<int>(), 0);
}

}  // namespace
