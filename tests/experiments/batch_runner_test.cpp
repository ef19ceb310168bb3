// The parallel executor of a batch on a deterministic stand-in for a mission (a pure function of the run),
// which is what makes the comparison of thread counts exact; the real missions' independence of --jobs is
// checked by the CLI tests.

#include "vsnav/experiments/batch_runner.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "vsnav/error.hpp"

namespace vsnav::experiments {
namespace {

using ::testing::HasSubstr;

report::MissionMetrics metrics_of(const BatchRun& run) {
  if (run.seed == 3 && run.method == "no-avoidance") {
    throw std::runtime_error("the renderer ran out of memory");
  }
  report::MissionMetrics m;
  m.seed = run.seed;
  m.method = run.method;
  m.success = run.seed % 2 == 0;
  m.final_position_error_m = 0.01 * static_cast<double>(run.seed);
  return m;
}

std::vector<BatchRun> runs() {
  const std::vector<std::string> methods{"full", "no-avoidance"};
  return plan_batch(random_suite(9), methods);
}

TEST(BatchRunner, GivesTheSameRecordsInTheBatchsOrderWhateverTheNumberOfThreads) {
  const auto plan = runs();
  const std::string one = batch_summary_json(make_batch_summary("b", plan.size(), run_batch(plan, 1, metrics_of)));
  for (const int jobs : {2, 3, 8, 64}) {
    const auto records = run_batch(plan, jobs, metrics_of);
    ASSERT_EQ(records.size(), plan.size());
    for (std::size_t i = 0; i < records.size(); ++i) {
      EXPECT_EQ(records[i].run.index, i);
    }
    EXPECT_EQ(batch_summary_json(make_batch_summary("b", plan.size(), records)), one) << jobs << " threads";
  }
}

TEST(BatchRunner, RecordsACrashAndGoesOn) {
  const auto records = run_batch(runs(), 2, metrics_of);
  int crashes = 0;
  for (const BatchRecord& record : records) {
    if (!record.metrics) {
      ++crashes;
      EXPECT_THAT(record.crash, HasSubstr("out of memory"));
      EXPECT_EQ(record.run.seed, 3u);
    }
  }
  EXPECT_EQ(crashes, 1);
}

TEST(BatchRunner, ReportsEveryRunOnceWithARisingCount) {
  std::set<std::size_t> finished;
  std::size_t last = 0;
  run_batch(runs(), 3, metrics_of, [&](std::size_t done, std::size_t total, const BatchRecord& record) {
    EXPECT_EQ(done, last + 1);
    EXPECT_EQ(total, 18u);
    last = done;
    EXPECT_TRUE(finished.insert(record.run.index).second);
  });
  EXPECT_EQ(finished.size(), 18u);
}

TEST(BatchRunner, NeedsAtLeastOneJob) {
  EXPECT_THROW(run_batch(runs(), 0, metrics_of), InputError);
}

}  // namespace
}  // namespace vsnav::experiments
