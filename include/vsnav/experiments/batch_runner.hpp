#pragma once

// Runs the missions of a batch on `jobs` threads. Each mission is independent (its own scenario, simulator,
// navigator and random streams), so the records do not depend on the number of threads or on which finished
// first: they come back in the batch's order.

#include <functional>
#include <span>
#include <vector>

#include "vsnav/experiments/batch_summary.hpp"

namespace vsnav::experiments {

/// Runs one mission and returns its metrics; anything it throws makes the run a crash.
using MissionRunner = std::function<report::MissionMetrics(const BatchRun&)>;

/// Told after each run: how many are done of how many, and the record of the one that just finished. Called
/// from the worker threads one at a time.
using BatchProgress = std::function<void(std::size_t done, std::size_t total, const BatchRecord& finished)>;

/// The record of every run, in the order of `runs`. `jobs` ≥ 1 threads (at most one per run); a run that throws
/// is recorded with its message in `crash` and the batch goes on. Once `stop_requested` says so no further run
/// starts (those running finish as their runner decides) and only the runs started have a record. Throws
/// InputError for jobs < 1.
std::vector<BatchRecord> run_batch(std::span<const BatchRun> runs, int jobs, const MissionRunner& run_mission,
                                   const BatchProgress& progress = {},
                                   const std::function<bool()>& stop_requested = {});

}  // namespace vsnav::experiments
