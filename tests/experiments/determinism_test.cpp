// Determinism (issue #10 item 4, #22 for routes): the same mission with the same seed writes the same
// trajectory.csv, byte for byte, and the same route metrics, whether it runs alone or beside another mission on
// `vsnav batch --jobs 2`'s worker threads (the batch runner, cv::setNumThreads(1) as the batch command sets it). A
// difference means hidden shared state (a global random generator, a static cache) or an uninitialised value: the
// sanitizer build runs this too.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <opencv2/core/utility.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "vsnav/experiments/batch_runner.hpp"
#include "vsnav/experiments/mission.hpp"
#include "vsnav/experiments/mission_recorder.hpp"
#include "vsnav/experiments/mission_setup.hpp"
#include "vsnav/report/trajectory_csv.hpp"

namespace {

using vsnav::experiments::BatchRun;

std::string contents(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A scenario of tests/data and how long to run it.
struct DeterminismCase {
  const char* file;
  double timeout_s;
};

class Determinism : public ::testing::TestWithParam<DeterminismCase> {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() / "vsnav_determinism_test";
    std::filesystem::remove_all(directory_);
    std::filesystem::create_directories(directory_);
    setup_ = vsnav::experiments::load_mission_setup(std::string(VSNAV_TEST_DATA_DIR) + "/" + GetParam().file);
    setup_.scenario.mission.timeout_s = GetParam().timeout_s;
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }

  // What `vsnav batch` does for one run, with trajectory.csv written to DIR/<index>/.
  vsnav::report::MissionMetrics run_one(const BatchRun& run) const {
    vsnav::experiments::MissionRecorder recorder(setup_.scenario, {});
    const auto outcome = vsnav::experiments::run_mission(
        setup_.scenario, run.seed, setup_.config,
        [&](const vsnav::navigation::TickReport& tick, const vsnav::sim::GroundTruth& truth,
            const vsnav::navigation::SensorFrame& frame) { recorder.observe(tick, truth, frame); });
    const auto folder = directory_ / std::to_string(run.index);
    std::filesystem::create_directories(folder);
    vsnav::report::TrajectoryCsvWriter csv(folder / "trajectory.csv");
    for (const auto& tick : recorder.ticks()) {
      csv.write(tick);
    }
    return recorder.finish(outcome, run.seed, run.method);
  }

  std::vector<BatchRun> runs(std::size_t count, std::size_t first_index) const {
    std::vector<BatchRun> plan(count);
    for (std::size_t i = 0; i < count; ++i) {
      plan[i].index = first_index + i;
      plan[i].seed = 3;
      plan[i].method = "full";
    }
    return plan;
  }

  std::filesystem::path directory_;
  vsnav::experiments::MissionSetup setup_;
};

TEST_P(Determinism, AMissionWritesTheSameTrajectoryAloneAndBesideAnotherOnTwoThreads) {
  cv::setNumThreads(1);
  const auto runner = [this](const BatchRun& run) { return run_one(run); };
  const auto alone = vsnav::experiments::run_batch(runs(1, 0), 1, runner);
  const auto together = vsnav::experiments::run_batch(runs(2, 1), 2, runner);
  ASSERT_TRUE(alone[0].metrics.has_value()) << alone[0].crash;
  const std::string reference = contents(directory_ / "0" / "trajectory.csv");
  EXPECT_GT(std::count(reference.begin(), reference.end(), '\n'), 100);
  for (const auto& record : together) {
    ASSERT_TRUE(record.metrics.has_value()) << record.crash;
    EXPECT_EQ(contents(directory_ / std::to_string(record.run.index) / "trajectory.csv"), reference)
        << "run " << record.run.index << " on two threads differs from the same mission alone";
    EXPECT_EQ(record.metrics->final_position_error_m, alone[0].metrics->final_position_error_m);
    EXPECT_EQ(record.metrics->route.has_value(), alone[0].metrics->route.has_value());
    if (record.metrics->route && alone[0].metrics->route) {
      EXPECT_EQ(record.metrics->route->stops_between_legs, alone[0].metrics->route->stops_between_legs);
      ASSERT_EQ(record.metrics->route->leg_records.size(), alone[0].metrics->route->leg_records.size());
      for (std::size_t leg = 0; leg < record.metrics->route->leg_records.size(); ++leg) {
        EXPECT_EQ(record.metrics->route->leg_records[leg].switch_error_m,
                  alone[0].metrics->route->leg_records[leg].switch_error_m);
      }
    }
  }
  if (!setup_.scenario.mission.route.empty()) {
    ASSERT_TRUE(alone[0].metrics->route.has_value());
    EXPECT_EQ(alone[0].metrics->route->legs_completed, 2);  // the switch and the goal: a whole route
  }
}

// 120 ticks of a single mission: long enough to detect, servo and avoid nothing; a whole route of two legs (19.5 s).
INSTANTIATE_TEST_SUITE_P(SingleMissionAndRoute, Determinism,
                         ::testing::Values(DeterminismCase{"short_mission.yaml", 8.0},
                                           DeterminismCase{"short_route.yaml", 30.0}),
                         [](const ::testing::TestParamInfo<DeterminismCase>& tested) {
                           return tested.index == 0 ? "short_mission" : "short_route";
                         });

}  // namespace
