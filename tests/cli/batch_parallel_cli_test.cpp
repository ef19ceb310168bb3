// The recipe of docs/experiments.md for a batch spread out by GNU parallel: `vsnav batch --shard {}/4` run by
// `parallel`, then `vsnav batch --merge`, gives the summary of the batch run in one piece.

#include <gtest/gtest.h>

#include <string>

#include "support/run_vsnav.hpp"
#include "support/short_mission_suite.hpp"

namespace {

using vsnav::testutil::read_json;
using vsnav::testutil::run_shell;
using vsnav::testutil::run_vsnav;
using vsnav::testutil::without_timing;

class ShardedBatchOnParallel : public vsnav::testutil::BatchFolderTest {};

TEST_F(ShardedBatchOnParallel, FourShardsRunByParallelMergeToTheSummaryOfTheWholeBatch) {
  // Four seeds of the short mission, one method: one (scenario, seed) pair per shard.
  vsnav::testutil::write_short_mission_suite(directory_, VSNAV_TEST_DATA_DIR, "[0, 1, 2, 3]", "[full]");
  // Both from the suite's folder: the summary records the suite's path as given.
  const std::string in_folder = "cd " + path("") + " && ";
  const auto whole = run_shell(in_folder + VSNAV_EXECUTABLE + " batch suite.yaml --quiet --jobs 2 --out whole");
  ASSERT_EQ(whole.exit_code, 0) << whole.output;

  const std::string recipe = in_folder + VSNAV_PROGRAM_PARALLEL + " --halt now,fail=1 " + VSNAV_EXECUTABLE +
                             " batch suite.yaml --quiet --jobs 1 --shard {}/4 --out part{} ::: 1 2 3 4";
  const auto shards = run_shell(recipe);
  ASSERT_EQ(shards.exit_code, 0) << recipe << "\n" << shards.output;
  for (int shard = 1; shard <= 4; ++shard) {
    const auto summary = read_json(directory_ / ("part" + std::to_string(shard)) / "summary.json");
    EXPECT_EQ(summary["runs"].size(), 1u) << "shard " << shard;
  }

  const auto merged = run_vsnav("batch --merge " + path("part1") + " " + path("part2") + " " + path("part3") + " " +
                                path("part4") + " --out " + path("merged"));
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_EQ(without_timing(read_json(directory_ / "merged" / "summary.json")),
            without_timing(read_json(directory_ / "whole" / "summary.json")));
}

}  // namespace
