#include "vsnav/experiments/batch_summary.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>
#include <vector>

#include "vsnav/error.hpp"

namespace vsnav::experiments {
namespace {

using ::testing::HasSubstr;

// A run's metrics made up for the aggregation: whether it succeeded, collided, and its numbers.
report::MissionMetrics metrics(bool success, bool collided, double error, double duration,
                               std::optional<double> ratio, double lost) {
  report::MissionMetrics m;
  m.success = success;
  m.failure_reason = success ? "" : collided ? "collided: the robot touched a wall at t = 3 s" : "timed-out: 180 s";
  m.collided = collided;
  m.final_position_error_m = error;
  m.duration_s = duration;
  m.path_length_ratio = ratio;
  m.target_lost_s = lost;
  m.version = "test";
  return m;
}

// Five missions of two methods: `full` succeeds on four (ratios 1.1, 1.2, 1.5, 1.3) and fails on one,
// `no-avoidance` collides twice, succeeds twice and crashes once.
std::vector<BatchRecord> made_up_records() {
  const std::vector<std::string> methods{"full", "no-avoidance"};
  const auto runs = plan_batch(random_suite(5), methods);
  std::vector<BatchRecord> records;
  const std::vector<report::MissionMetrics> full{
      metrics(true, false, 0.01, 40.0, 1.1, 5.0), metrics(true, false, 0.02, 50.0, 1.2, 6.0),
      metrics(false, false, 0.90, 180.0, std::nullopt, 20.0), metrics(true, false, 0.03, 45.0, 1.5, 7.0),
      metrics(true, false, 0.02, 42.0, 1.3, 4.0)};
  const std::vector<std::optional<report::MissionMetrics>> baseline{
      metrics(false, true, 1.5, 20.0, std::nullopt, 0.0), metrics(true, false, 0.05, 30.0, 1.05, 0.0),
      std::nullopt, metrics(false, true, 2.5, 25.0, std::nullopt, 0.0), metrics(true, false, 0.04, 33.0, 1.07, 0.0)};
  for (const BatchRun& run : runs) {
    BatchRecord record{run, {}, {}};
    if (run.method == "full") {
      record.metrics = full[run.mission];
    } else {
      record.metrics = baseline[run.mission];
      if (!record.metrics) {
        record.crash = "internal error: made up";
      }
    }
    records.push_back(record);
  }
  return records;
}

TEST(BatchMedian, IsTheMiddleValueOrTheMeanOfTheMiddleTwo) {
  EXPECT_EQ(median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_EQ(median({}), std::nullopt);
}

TEST(BatchSummary, CountsRatesAndMediansPerMethod) {
  const auto summaries = summarize_batch(made_up_records());
  ASSERT_EQ(summaries.size(), 2u);
  const MethodSummary& full = summaries[0];
  EXPECT_EQ(full.method, "full");
  EXPECT_EQ(full.runs, 5);
  EXPECT_DOUBLE_EQ(full.success_rate, 0.8);
  EXPECT_EQ(full.collisions, 0);
  EXPECT_EQ(full.crashes, 0);
  EXPECT_DOUBLE_EQ(*full.final_position_error_m, 0.02);  // all five runs
  EXPECT_DOUBLE_EQ(*full.time_to_goal_s, 43.5);          // successful runs: 40, 42, 45, 50
  EXPECT_DOUBLE_EQ(*full.path_length_ratio, 1.25);       // 1.1, 1.2, 1.3, 1.5
  EXPECT_DOUBLE_EQ(*full.target_lost_s, 6.0);
  const MethodSummary& baseline = summaries[1];
  EXPECT_EQ(baseline.method, "no-avoidance");
  EXPECT_EQ(baseline.runs, 5);
  EXPECT_DOUBLE_EQ(baseline.success_rate, 0.4);
  EXPECT_EQ(baseline.collisions, 2);
  EXPECT_EQ(baseline.crashes, 1);
  EXPECT_DOUBLE_EQ(*baseline.final_position_error_m, 0.775);  // the four that did not crash: 0.04, 0.05, 1.5, 2.5
  EXPECT_DOUBLE_EQ(*baseline.path_length_ratio, 1.06);
}

// Two routes, each run by `full` (60 and 80 s, no stop between legs, 1 at the final goal each; the second leaves its
// last leg undone) and by `stop-at-each-key` (100 and 120 s, 3 and 2 stops).
std::vector<BatchRecord> made_up_route_records() {
  const std::vector<std::string> methods{"full", "stop-at-each-key"};
  std::vector<BatchRecord> records;
  for (const BatchRun& run : plan_batch(random_suite(2, "route"), methods)) {
    const bool full = run.method == "full";
    report::MissionMetrics m = metrics(true, false, 0.01, (full ? 60.0 : 100.0) + 20.0 * run.mission, 1.2, 3.0);
    m.route = report::RouteMetrics{.legs = 3,
                                   .legs_completed = full && run.mission == 1 ? 2 : 3,
                                   .stops_between_legs = full ? 0 : 3 - static_cast<int>(run.mission),
                                   .stops_at_final_goal = full ? 1 : 0,
                                   .leg_records = {}};
    records.push_back({run, m, {}});
  }
  return records;
}

TEST(BatchSummary, CountsTheStopsBetweenLegsOfRoutesAndComparesTheirTimeWithTheNaiveChain) {
  const auto records = made_up_route_records();
  const BatchSummary summary = make_batch_summary("--random 2 --layout route", records.size(), records);
  ASSERT_EQ(summary.methods.size(), 2u);
  ASSERT_TRUE(summary.methods[0].routes.has_value());
  EXPECT_EQ(summary.methods[0].routes->runs, 2);
  EXPECT_EQ(summary.methods[0].routes->stops_between_legs, 0);
  EXPECT_EQ(summary.methods[0].routes->stops_at_final_goal, 2);
  EXPECT_DOUBLE_EQ(summary.methods[0].routes->legs_completed, 5.0 / 6.0);
  EXPECT_EQ(summary.methods[1].routes->stops_between_legs, 5);
  const std::string md = batch_summary_markdown(summary);
  EXPECT_THAT(md, HasSubstr("| stop-at-each-key | 2 | 5 | 0 | 100.0 % |"));
  EXPECT_THAT(md, HasSubstr("| full | 2 | 0 | 2 | 83.3 % |"));
  EXPECT_THAT(md, HasSubstr("PASS full: 0 stops between legs (target 0)"));
  EXPECT_THAT(md, HasSubstr("PASS full: median final position error 0.0100 m on routes"));
  EXPECT_THAT(md, HasSubstr("PASS full: median time to goal 70.0 s = 0.64 × stop-at-each-key's 110.0 s (target ≤ 0.8)"));
  EXPECT_THAT(batch_summary_json(summary), HasSubstr("\"stops_between_legs\": 5"));
  EXPECT_THAT(batch_summary_json(summary), HasSubstr("\"stops_at_final_goal\": 2"));
  // A batch without routes says nothing of them.
  const auto plain = made_up_records();
  EXPECT_FALSE(summarize_batch(plain)[0].routes.has_value());
  EXPECT_THAT(batch_summary_markdown(make_batch_summary("--random 5", plain.size(), plain)),
              testing::Not(HasSubstr("## Routes")));
}

TEST(BatchSummary, AddsUpThePeoplesCollisionsWhileMovingAndWhileStoppedPerMethod) {
  std::vector<BatchRecord> records;
  const std::vector<std::string> methods{"full"};
  const auto runs = plan_batch(random_suite(3, "people"), methods);
  const std::vector<report::PeopleMetrics> people{{0, 1, -0.01, 2.0}, {1, 0, -0.02, 4.0}, {0, 0, 0.3, 9.0}};
  for (const BatchRun& run : runs) {
    report::MissionMetrics m = metrics(run.mission == 2, run.mission != 2, 0.01, 40.0, 1.1, 0.0);
    m.people = people[run.mission];
    records.push_back({run, m, {}});
  }
  const BatchSummary summary = make_batch_summary("--random 3 --layout people", records.size(), records);
  ASSERT_TRUE(summary.methods[0].people.has_value());
  EXPECT_EQ(summary.methods[0].people->runs, 3);
  EXPECT_EQ(summary.methods[0].people->collisions_robot_moving, 1);
  EXPECT_EQ(summary.methods[0].people->collisions_while_stopped, 1);
  EXPECT_DOUBLE_EQ(*summary.methods[0].people->least_clearance_people_m, -0.02);
  EXPECT_DOUBLE_EQ(*summary.methods[0].people->time_yielding_s, 4.0);
  EXPECT_THAT(batch_summary_markdown(summary), HasSubstr("| full | 3 | 1 | 1 | -0.020 | 4.0 |"));
  EXPECT_THAT(batch_summary_markdown(summary), HasSubstr("FAIL full: 1 collisions while moving (target 0)"));
  EXPECT_THAT(batch_summary_json(summary), HasSubstr("\"collisions_while_stopped\": 1"));
}

TEST(BatchSummary, DoesNotDependOnTheOrderInWhichRunsFinished) {
  auto records = made_up_records();
  const std::string in_order = batch_summary_json(make_batch_summary("--random 5", records.size(), records));
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 5; ++trial) {
    std::shuffle(records.begin(), records.end(), rng);
    EXPECT_EQ(batch_summary_json(make_batch_summary("--random 5", records.size(), records)), in_order);
  }
}

TEST(BatchSummary, MarkdownHasTheTableTheTargetsAndTheCrashes) {
  const auto records = made_up_records();
  const std::string md = batch_summary_markdown(make_batch_summary("--random 5", records.size(), records));
  EXPECT_THAT(md, HasSubstr("| full | 5 | 80.0 % | 0 | 0 | 0.0200 | 43.5 | 1.250 | 6.0 |"));
  EXPECT_THAT(md, HasSubstr("FAIL full: success rate 80.0 % (target ≥ 95 %)"));
  EXPECT_THAT(md, HasSubstr("PASS full: 0 collisions"));
  EXPECT_THAT(md, HasSubstr("PASS full: median path length ratio 1.250"));
  EXPECT_THAT(md, HasSubstr("0005_random2_s2_no-avoidance: internal error: made up"));
  EXPECT_THAT(md, HasSubstr("| full | 1 | timed-out |"));
  EXPECT_THAT(md, HasSubstr("| no-avoidance | 2 | collided |"));
}

TEST(BatchSummary, MarkdownGroupsTheNavigatorsReasonsForGivingUpWhateverTheirNumbers) {
  auto records = made_up_records();
  records[0].metrics->success = false;  // full on mission 0 fails too, besides mission 2
  for (BatchRecord& record : records) {
    if (record.run.method == "full" && record.metrics && !record.metrics->success) {
      record.metrics->failure_reason = "failed: the target was lost for more than " +
                                       std::to_string(60 + record.run.mission) + ".5 s";
    }
  }
  const std::string md = batch_summary_markdown(make_batch_summary("--random 5", records.size(), records));
  EXPECT_THAT(md, HasSubstr("| full | 2 | failed: the target was lost for more than N s |"));  // 60.5 s and 62.5 s
}

TEST(BatchSummary, TotalsTheStereoFallbacksPerMethodAndShowsThemPerRun) {
  auto records = made_up_records();
  // full: 3 and 4 ticks on wheels in missions 0 and 1; the crashed no-avoidance run (mission 2) has none to add.
  records[0].metrics->stereo_fallbacks = 3;
  records[2].metrics->stereo_fallbacks = 4;
  records[3].metrics->stereo_fallbacks = 5;
  const BatchSummary summary = make_batch_summary("--random 5", records.size(), records);
  ASSERT_EQ(summary.methods.size(), 2u);
  EXPECT_EQ(summary.methods[0].stereo_fallbacks, 7);
  EXPECT_EQ(summary.methods[1].stereo_fallbacks, 5);
  const auto json = batch_summary_json(summary);
  EXPECT_THAT(json, HasSubstr("\"stereo_fallbacks\": 7"));
  const std::string md = batch_summary_markdown(summary);
  EXPECT_THAT(md, HasSubstr("| target lost [s] | stereo fallbacks |"));
  EXPECT_THAT(md, HasSubstr("| 6.0 | 7 |"));  // full's median time without the target, then its total
  EXPECT_THAT(md, HasSubstr("| 0000_random0_s0_full | success | 0.0100 | 0.000 | 3 |"));
}

TEST(BatchSummary, RecordsTheSettingsOfEveryRun) {
  const auto records = made_up_records();
  const BatchSummary summary =
      make_batch_summary("--random 5", records.size(), records, {"mission.timeout_s=60", "avoidance.d0=0.7"});
  EXPECT_THAT(batch_summary_json(summary), HasSubstr("\"settings\": [\n    \"mission.timeout_s=60\",\n    \"avoidance.d0=0.7\"\n  ]"));
  EXPECT_THAT(batch_summary_markdown(summary),
              HasSubstr("Every run with `--set mission.timeout_s=60` `--set avoidance.d0=0.7`."));
}

class BatchMerge : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() /
                 ("vsnav_batch_merge_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }

  // Writes shard `index` of `count` of the made-up batch to its own folder.
  std::filesystem::path write_shard(int index, int count, const std::string& label = "--random 5",
                                    const std::vector<std::string>& settings = {}) const {
    const auto records = made_up_records();
    std::vector<BatchRun> runs;
    for (const BatchRecord& record : records) {
      runs.push_back(record.run);
    }
    std::vector<BatchRecord> mine;
    for (const BatchRun& run : select_shard(runs, {index, count})) {
      mine.push_back(records[run.index]);
    }
    const auto dir = directory_ / ("shard" + std::to_string(index));
    write_batch_summary(make_batch_summary(label, records.size(), mine, settings), dir);
    return dir;
  }

  std::filesystem::path directory_;
};

TEST_F(BatchMerge, MergedShardsGiveTheSummaryOfTheWholeBatch) {
  const auto records = made_up_records();
  const std::string whole = batch_summary_json(make_batch_summary("--random 5", records.size(), records));
  const std::vector<std::filesystem::path> shards{write_shard(3, 3), write_shard(1, 3), write_shard(2, 3)};
  EXPECT_EQ(batch_summary_json(merge_batch_summaries(shards)), whole);
}

TEST_F(BatchMerge, KeepsTheSettingsAndRefusesShardsRunWithOtherOnes) {
  const std::vector<std::string> settings{"avoidance.d0=0.7"};
  const std::vector<std::filesystem::path> same{write_shard(1, 2, "--random 5", settings),
                                                write_shard(2, 2, "--random 5", settings)};
  EXPECT_EQ(merge_batch_summaries(same).settings, settings);
  std::filesystem::remove_all(directory_);
  const std::vector<std::filesystem::path> other{write_shard(1, 2, "--random 5", settings), write_shard(2, 2)};
  try {
    merge_batch_summaries(other);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("other --set changes"));
  }
}

TEST_F(BatchMerge, AShardGivenTwiceIsAnInputError) {
  const std::vector<std::filesystem::path> shards{write_shard(1, 2), write_shard(1, 2)};
  try {
    merge_batch_summaries(shards);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("give each shard once"));
  }
}

TEST_F(BatchMerge, ShardsOfDifferentBatchesAreAnInputError) {
  const std::vector<std::filesystem::path> shards{write_shard(1, 2), write_shard(2, 2, "suite.yaml")};
  EXPECT_THROW(merge_batch_summaries(shards), InputError);
  EXPECT_THROW(merge_batch_summaries(std::vector<std::filesystem::path>{directory_ / "nothing"}), InputError);
}

}  // namespace
}  // namespace vsnav::experiments
