#pragma once

// report.html: a mission on one page — the verdict, the metrics table, the behaviours with their start times,
// the map, the time series and (with --video) the camera video. The images and the video are linked by their
// names in the same folder, so the page opens offline and stays small.

#include <filesystem>
#include <optional>
#include <string>

#include "vsnav/report/mission_metrics.hpp"

namespace vsnav::report {

/// The files the page links, relative to its folder; an empty name leaves that part out.
struct MissionReportFiles {
  std::string map = "map.svg";                 //!< the map (SVG scales in the browser)
  std::string timeseries = "timeseries.png";   //!< υ, ω, λ, visual error, behaviour
  std::string video;                           //!< camera.mp4 when the run made one
  std::string trajectory = "trajectory.csv";   //!< one row per tick
  std::string metrics = "metrics.json";        //!< the metrics as JSON
};

/// The page as HTML text (every text from the run is escaped).
std::string mission_report_html(const MissionMetrics& metrics, const MissionReportFiles& files);

/// Writes the page to `path`; throws InputError when it cannot be written.
void write_mission_report(const MissionMetrics& metrics, const MissionReportFiles& files,
                          const std::filesystem::path& path);

}  // namespace vsnav::report
