// `vsnav batch` as a user runs it: a small suite of short missions, the summary and the runs it writes, the
// independence of --jobs, shards and their merge, and bad input.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "support/run_vsnav.hpp"
#include "support/short_mission_suite.hpp"

namespace {

using ::testing::HasSubstr;
using vsnav::testutil::read_json;
using vsnav::testutil::run_vsnav;
using vsnav::testutil::without_timing;

class BatchCommand : public vsnav::testutil::BatchFolderTest {
 protected:
  void SetUp() override {
    BatchFolderTest::SetUp();
    // Two seeds of the short mission with a 12 s timeout, two methods: four runs of a few seconds each.
    vsnav::testutil::write_short_mission_suite(directory_, VSNAV_TEST_DATA_DIR, "[0, 1]", "[full, no-avoidance]");
  }

  std::string suite() const { return path("suite.yaml"); }
};

TEST_F(BatchCommand, WritesOneRecordPerMethodAndEveryRunsMetrics) {
  const auto outcome = run_vsnav("batch " + suite() + " --quiet --jobs 2 --out " + path("all"));
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const auto summary = read_json(directory_ / "all" / "summary.json");
  ASSERT_EQ(summary["methods"].size(), 2u);
  for (const auto& method : summary["methods"]) {
    EXPECT_EQ(method["runs"], 2);
    for (const char* key : {"method", "runs", "success_rate", "collisions", "crashes", "final_position_error_m",
                            "time_to_goal_s", "path_length_ratio", "target_lost_s"}) {
      EXPECT_TRUE(method.contains(key)) << key;
    }
  }
  EXPECT_EQ(summary["methods"][0]["method"], "full");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(directory_ / "all" / "runs")) {
    files += entry.path().extension() == ".json" ? 1 : 0;
  }
  EXPECT_EQ(files, 4);
  EXPECT_TRUE(std::filesystem::is_regular_file(directory_ / "all" / "summary.md"));
  EXPECT_THAT(outcome.output, HasSubstr("no-avoidance"));
}

TEST_F(BatchCommand, TheResultDependsNeitherOnTheJobsNorOnTheShards) {
  ASSERT_EQ(run_vsnav("batch " + suite() + " --quiet --jobs 1 --out " + path("one")).exit_code, 0);
  ASSERT_EQ(run_vsnav("batch " + suite() + " --quiet --jobs 3 --out " + path("three")).exit_code, 0);
  const auto whole = without_timing(read_json(directory_ / "one" / "summary.json"));
  EXPECT_EQ(without_timing(read_json(directory_ / "three" / "summary.json")), whole);
  ASSERT_EQ(run_vsnav("batch " + suite() + " --quiet --jobs 2 --shard 1/2 --out " + path("s1")).exit_code, 0);
  ASSERT_EQ(run_vsnav("batch " + suite() + " --quiet --jobs 2 --shard 2/2 --out " + path("s2")).exit_code, 0);
  const auto shard = read_json(directory_ / "s1" / "summary.json");
  EXPECT_EQ(shard["runs"].size(), 2u);  // one (scenario, seed) pair with both methods
  const auto merged = run_vsnav("batch --merge " + path("s2") + " " + path("s1") + " --out " + path("merged"));
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_EQ(without_timing(read_json(directory_ / "merged" / "summary.json")), whole);
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(directory_ / "merged" / "runs")) {
    files += entry.path().extension() == ".json" ? 1 : 0;
  }
  EXPECT_EQ(files, 4);
}

TEST_F(BatchCommand, BadInputIsExit2WithAMessage) {
  const auto no_out = run_vsnav("batch " + suite());
  EXPECT_EQ(no_out.exit_code, 2);
  EXPECT_THAT(no_out.output, HasSubstr("--out"));
  const auto shard = run_vsnav("batch " + suite() + " --shard 3/2 --out " + path("x"));
  EXPECT_EQ(shard.exit_code, 2);
  EXPECT_THAT(shard.output, HasSubstr("I/N"));
  std::ofstream(directory_ / "bad.yaml") << "scenarios:\n  - file: short.yaml\n    seeds: [0]\n    colour: red\n";
  const auto bad = run_vsnav("batch '" + (directory_ / "bad.yaml").string() + "' --out " + path("x"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.output, HasSubstr("scenarios[0].colour"));
  const auto method = run_vsnav("batch --random 2 --method teleport --out " + path("x"));
  EXPECT_EQ(method.exit_code, 2);
  EXPECT_THAT(method.output, HasSubstr("teleport"));
}

}  // namespace
