#pragma once

// The reproductions of the thesis's figures, by name (`vsnav experiment NAME`, `vsnav experiment --list`).

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace vsnav::experiments {

struct ExperimentInfo {
  std::string name;         //!< what `vsnav experiment NAME` takes
  std::string description;  //!< one line: what it reproduces
};

/// Every experiment, in the thesis's order.
const std::vector<ExperimentInfo>& experiment_list();

/// What a run produced.
struct ExperimentOutcome {
  std::vector<std::filesystem::path> files;  //!< everything written, summary.json included
  std::vector<std::string> report_lines;     //!< a human-readable summary, one line each (targets PASS/FAIL)
  bool targets_met = false;                  //!< every target of the issue that applies holds
};

/// Runs the experiment `name`, writing CSV, PNG plots and summary.json into `out_dir` (created if needed).
/// Throws InputError for an unknown name (the message lists the known ones) or a directory that cannot be
/// written.
ExperimentOutcome run_experiment(std::string_view name, const std::filesystem::path& out_dir);

}  // namespace vsnav::experiments
