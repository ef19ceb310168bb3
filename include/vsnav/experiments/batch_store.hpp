#pragma once

// The `runs/` folder of a batch as the batch goes (`vsnav batch`, docs/reliability.md "Nothing lost"): a run
// is marked started before it runs (`ID.started`, holding how many times it was started), and its result is
// written the moment it ends (`ID.json`, the run's metrics.json; or `ID.crash.txt`, what it threw). A batch
// stopped in any way — SIGINT, SIGTERM, a killed process — leaves every finished run on disk, and
// `vsnav batch --resume` reads them back and runs only the others. A run found started but never finished
// took the process down with it (or was killed with it): it is run again, and recorded as a crash once it has
// been started `max_attempts` times without finishing.

#include <filesystem>
#include <optional>
#include <span>
#include <vector>

#include "vsnav/experiments/batch_summary.hpp"

namespace vsnav::experiments {

class BatchStore {
 public:
  /// Creates `out_dir`/runs; throws InputError when it cannot.
  explicit BatchStore(std::filesystem::path out_dir);

  /// The result written for `run` earlier: its metrics (unless marked interrupted) or its crash; nothing
  /// when it has none. Throws InputError when the file is there but is not a run's result.
  std::optional<BatchRecord> finished(const BatchRun& run) const;
  /// How many times `run` was started without a result (0 when never, or when it finished).
  int unfinished_starts(const BatchRun& run) const;
  /// Marks `run` started once more.
  void start(const BatchRun& run);
  /// Writes the result of `record.run` and clears its start mark.
  void save(const BatchRecord& record);
  /// Clears the start mark of a run stopped from outside: it is to run again, not a crash.
  void abandon(const BatchRun& run);
  /// Removes every file of `run`, its outputs folder included (a new batch in an old folder must not resume from
  /// the old results).
  void clear(const BatchRun& run);
  /// The folder for `run`'s own outputs, as `vsnav run` writes them (`vsnav batch --run-outputs`): runs/ID/.
  std::filesystem::path outputs_dir(const BatchRun& run) const { return runs_dir_ / run.id(); }

  const std::filesystem::path& runs_dir() const { return runs_dir_; }

 private:
  std::filesystem::path file(const BatchRun& run, const char* suffix) const;
  std::filesystem::path runs_dir_;
};

/// What a resumed batch still has to do.
struct BatchResume {
  std::vector<BatchRecord> done;  //!< results read back, and the runs that died `max_attempts` times (crashes)
  std::vector<BatchRun> to_run;   //!< in the batch's order
};

/// Splits `runs` into those with a result in `store` and those to run (again). A run started `max_attempts`
/// (≥ 1) times without a result is recorded as a crash saying so.
BatchResume resume_batch(std::span<const BatchRun> runs, const BatchStore& store, int max_attempts = 2);

}  // namespace vsnav::experiments
