#pragma once

// report.html of `vsnav replay`: a replayed bag on one page — what the navigator did (its final state, behaviours,
// commands, λ, the target out of sight, its stops, how far its commands are from the recorded ones), what the
// ground truth says when the bag has one, the map (with a scenario) and the time series. Files are linked by
// their names in the same folder, as in vsnav run's report.html.

#include <filesystem>
#include <string>

#include "vsnav/report/replay_metrics.hpp"

namespace vsnav::report {

/// The files the page links, relative to its folder; an empty name leaves that part out.
struct ReplayReportFiles {
  std::string map;                             //!< the map; only with a scenario
  std::string timeseries = "timeseries.png";   //!< υ, ω, λ, visual error, behaviour
  std::string trajectory = "trajectory.csv";   //!< one row per tick
  std::string commands = "commands.csv";       //!< replayed and recorded commands
  std::string metrics = "metrics.json";        //!< the metrics as JSON
};

/// The page as HTML text (every text from the bag is escaped).
std::string replay_report_html(const ReplayMetrics& metrics, const ReplayReportFiles& files);

/// Writes the page to `path`; throws InputError when it cannot be written.
void write_replay_report(const ReplayMetrics& metrics, const ReplayReportFiles& files,
                         const std::filesystem::path& path);

}  // namespace vsnav::report
