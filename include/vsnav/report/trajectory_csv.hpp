#pragma once

// trajectory.csv: one row per tick, written as the run goes (each row is flushed), so that an interrupted run
// leaves every tick it made. Columns (units in the header's names):
//   t_s, x_m, y_m, theta_rad                      true pose
//   est_x_m, est_y_m, est_theta_rad               the navigator's estimate
//   v_mps, omega_radps                            the command
//   behavior, lambda, visual_error_px, target, clearance_m
// Numbers are written with 9 significant digits (a NaN visual error as "nan"), so the same run always writes
// the same bytes.

#include <filesystem>
#include <fstream>
#include <vector>

#include "vsnav/report/mission_record.hpp"

namespace vsnav::report {

/// The header row, without the line end.
const char* trajectory_csv_header();

class TrajectoryCsvWriter {
 public:
  /// Creates (or truncates) `path` and writes the header; throws InputError when it cannot be written.
  explicit TrajectoryCsvWriter(const std::filesystem::path& path);

  /// Appends one row and flushes it; throws InputError when the write fails (disk full).
  void write(const MissionTick& tick);

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::ofstream out_;
};

/// The ticks of a trajectory.csv (to plot a finished run again, or compare two runs); throws InputError naming
/// the file and line when it is not one.
std::vector<MissionTick> read_trajectory_csv(const std::filesystem::path& path);

}  // namespace vsnav::report
