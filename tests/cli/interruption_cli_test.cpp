// Nothing lost (issue #10 item 3): `vsnav run` stopped by SIGINT or SIGTERM leaves a trajectory.csv up to its
// last tick and a metrics.json that says it was interrupted; `vsnav batch` stopped by SIGINT goes on with
// --resume and ends with the summary an uninterrupted batch writes; a run that took the batch process down
// twice is recorded as a crash.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/interrupt_vsnav.hpp"
#include "support/run_vsnav.hpp"
#include "support/short_mission_suite.hpp"

namespace {

using ::testing::HasSubstr;
using vsnav::testutil::interrupt_vsnav;
using vsnav::testutil::run_vsnav;

nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::vector<std::string> lines_of(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line);
  }
  return lines;
}

class Interruption : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() /
                 ("vsnav_interruption_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(directory_);
    std::filesystem::create_directories(directory_);
    vsnav::testutil::write_short_mission_suite(directory_, VSNAV_TEST_DATA_DIR, "[0, 1, 2]", "[full]");
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }

  // vsnav run stopped by `signal` once trajectory.csv has 40 rows.
  void expect_interrupted_run_keeps_everything(int signal, int expected_exit, const std::string& name) {
    const std::filesystem::path out = directory_ / "out";
    const std::filesystem::path csv = out / "trajectory.csv";
    const int exit_code = interrupt_vsnav({"run", (directory_ / "short.yaml").string(), "--out", out.string()},
                                          directory_ / "log.txt",
                                          [&] { return std::filesystem::exists(csv) && lines_of(csv).size() > 40; },
                                          signal);
    EXPECT_EQ(exit_code, expected_exit);
    const std::vector<std::string> rows = lines_of(csv);
    ASSERT_GT(rows.size(), 40u);
    for (const std::string& row : rows) {
      EXPECT_EQ(std::count(row.begin(), row.end(), ','), 13) << row;  // every row whole: 14 columns
    }
    const nlohmann::json metrics = read_json(out / "metrics.json");
    EXPECT_TRUE(metrics["interrupted"].get<bool>());
    EXPECT_FALSE(metrics["success"].get<bool>());
    EXPECT_THAT(metrics["failure_reason"].get<std::string>(), HasSubstr(name));
    const double last_t = std::stod(rows.back().substr(0, rows.back().find(',')));
    EXPECT_NEAR(metrics["duration_s"].get<double>(), last_t, 1e-6);  // metrics.json covers the ticks written
    EXPECT_TRUE(std::filesystem::exists(out / "map.png"));
    EXPECT_TRUE(std::filesystem::exists(out / "report.html"));
  }

  std::filesystem::path directory_;
};

TEST_F(Interruption, RunStoppedBySigintKeepsEveryTickAndSaysSo) {
  expect_interrupted_run_keeps_everything(SIGINT, 130, "SIGINT");
}

TEST_F(Interruption, RunStoppedBySigtermKeepsEveryTickAndSaysSo) {
  expect_interrupted_run_keeps_everything(SIGTERM, 143, "SIGTERM");
}

TEST_F(Interruption, BatchStoppedBySigintResumesToTheSummaryOfAnUninterruptedBatch) {
  const std::string suite = (directory_ / "suite.yaml").string();
  const std::filesystem::path out = directory_ / "stopped";
  const auto one_run_done = [&] {
    if (!std::filesystem::is_directory(out / "runs")) {
      return false;
    }
    for (const auto& entry : std::filesystem::directory_iterator(out / "runs")) {
      if (entry.path().extension() == ".json") {
        return true;
      }
    }
    return false;
  };
  const int exit_code = interrupt_vsnav({"batch", suite, "--out", out.string(), "--jobs", "1", "--quiet"},
                                        directory_ / "log.txt", one_run_done, SIGINT);
  EXPECT_EQ(exit_code, 130);
  const nlohmann::json partial = read_json(out / "summary.json");
  EXPECT_GE(partial["runs_here"].get<int>(), 1);
  EXPECT_LT(partial["runs_here"].get<int>(), 3);

  const auto resumed = run_vsnav("batch '" + suite + "' --out '" + out.string() + "' --jobs 1 --resume --quiet");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  const auto fresh = run_vsnav("batch '" + suite + "' --out '" + (directory_ / "fresh").string() + "' --jobs 1 --quiet");
  ASSERT_EQ(fresh.exit_code, 0) << fresh.output;
  nlohmann::json a = read_json(out / "summary.json");
  nlohmann::json b = read_json(directory_ / "fresh" / "summary.json");
  for (nlohmann::json* summary : {&a, &b}) {
    for (auto& run : (*summary)["runs"]) {
      run["metrics"].erase("real_time_factor");  // the machine's load, not the run
    }
  }
  EXPECT_EQ(a, b);
  for (const auto& entry : std::filesystem::directory_iterator(out / "runs")) {
    EXPECT_NE(entry.path().extension(), ".started") << entry.path();
  }
}

TEST_F(Interruption, ARunThatTookTheBatchDownTwiceIsACrashOnResume) {
  const std::string suite = (directory_ / "suite.yaml").string();
  const std::filesystem::path out = directory_ / "died";
  ASSERT_EQ(run_vsnav("batch '" + suite + "' --out '" + out.string() + "' --jobs 2 --quiet").exit_code, 0);
  // As a process killed twice during run 1 leaves it: no result, started twice.
  std::filesystem::remove(out / "runs" / "0001_short_s1_full.json");
  std::ofstream(out / "runs" / "0001_short_s1_full.started") << "2\n";
  const auto resumed = run_vsnav("batch '" + suite + "' --out '" + out.string() + "' --resume --quiet");
  EXPECT_EQ(resumed.exit_code, 3) << resumed.output;  // a crash in the batch
  const nlohmann::json summary = read_json(out / "summary.json");
  EXPECT_EQ(summary["methods"][0]["crashes"].get<int>(), 1);
  EXPECT_THAT(summary["runs"][1]["crash"].get<std::string>(), HasSubstr("died during this run 2 times"));
}

TEST_F(Interruption, ABatchWithoutResumeStartsAfresh) {
  const std::string suite = (directory_ / "suite.yaml").string();
  const std::filesystem::path out = directory_ / "again";
  std::filesystem::create_directories(out / "runs");
  std::ofstream(out / "runs" / "0000_short_s0_full.crash.txt") << "an old crash";
  ASSERT_EQ(run_vsnav("batch '" + suite + "' --out '" + out.string() + "' --quiet").exit_code, 0);
  EXPECT_EQ(read_json(out / "summary.json")["methods"][0]["crashes"].get<int>(), 0);
}

}  // namespace
