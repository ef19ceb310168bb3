#include "vsnav/experiments/batch_runner.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <string>
#include <thread>

#include "vsnav/error.hpp"

namespace vsnav::experiments {

std::vector<BatchRecord> run_batch(std::span<const BatchRun> runs, int jobs, const MissionRunner& run_mission,
                                   const BatchProgress& progress, const std::function<bool()>& stop_requested) {
  if (jobs < 1) {
    throw InputError("--jobs: the number of parallel missions must be ≥ 1, got " + std::to_string(jobs));
  }
  std::vector<BatchRecord> records(runs.size());
  std::vector<char> started(runs.size(), 0);  // char, not bool: each thread writes its own elements
  std::atomic<std::size_t> next{0};
  std::mutex report_mutex;
  std::size_t done = 0;
  const auto work = [&] {
    for (std::size_t i = next++; i < runs.size(); i = next++) {
      if (stop_requested && stop_requested()) {
        return;
      }
      started[i] = 1;
      BatchRecord& record = records[i];
      record.run = runs[i];
      try {
        record.metrics = run_mission(runs[i]);
      } catch (const std::exception& e) {
        // A crash is a result of the batch, reported in the summary; the other missions still run.
        record.crash = e.what();
      }
      const std::lock_guard lock(report_mutex);
      ++done;
      if (progress) {
        progress(done, runs.size(), record);
      }
    }
  };
  const std::size_t threads = std::min(static_cast<std::size_t>(jobs), std::max<std::size_t>(runs.size(), 1));
  {
    std::vector<std::jthread> workers;  // joined at the end of this block, before records is handed back
    for (std::size_t t = 1; t < threads; ++t) {
      workers.emplace_back(work);
    }
    work();
  }
  std::vector<BatchRecord> ran;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (started[i] != 0) {
      ran.push_back(std::move(records[i]));
    }
  }
  return ran;
}

}  // namespace vsnav::experiments
