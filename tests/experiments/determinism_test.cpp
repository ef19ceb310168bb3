// Determinism (issue #10 item 4): the same mission with the same seed writes the same trajectory.csv, byte
// for byte, whether it runs alone or beside another mission on `vsnav batch --jobs 2`'s worker threads (the
// batch runner, cv::setNumThreads(1) as the batch command sets it). A difference means hidden shared state
// (a global random generator, a static cache) or an uninitialised value: the sanitizer build runs this too.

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

class Determinism : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() / "vsnav_determinism_test";
    std::filesystem::remove_all(directory_);
    std::filesystem::create_directories(directory_);
    setup_ = vsnav::experiments::load_mission_setup(std::string(VSNAV_TEST_DATA_DIR) + "/short_mission.yaml");
    setup_.scenario.mission.timeout_s = 8.0;  // 120 ticks: long enough to detect, servo and avoid nothing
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

TEST_F(Determinism, AMissionWritesTheSameTrajectoryAloneAndBesideAnotherOnTwoThreads) {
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
  }
}

}  // namespace
