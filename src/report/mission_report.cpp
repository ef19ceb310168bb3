#include "vsnav/report/mission_report.hpp"

#include <fstream>
#include <string>

#include "vsnav/error.hpp"
#include "html_text.hpp"
#include "text_file.hpp"

namespace vsnav::report {

using html_text::escape;
using html_text::number;
using html_text::row;

namespace {

// A route's numbers and a table with a row per leg begun.
std::string route_section(const RouteMetrics& route) {
  std::string html = "<h2>Route</h2>\n<table>\n<tr><th>key</th><td>value</td><td>meaning</td></tr>\n";
  html += row("legs", std::to_string(route.legs), "key views of the route");
  html += row("legs_completed", std::to_string(route.legs_completed),
              "key views passed, and the last one when the robot stopped at it");
  html += row("stops_between_legs", std::to_string(route.stops_between_legs),
              "times the robot stood (|υ| < 0.02 m/s for more than 0.5 s), bar the final stop and those at the "
              "final goal");
  html += row("stops_at_final_goal", std::to_string(route.stops_at_final_goal),
              "stands that began on the last leg within 1 m of its key view: the docking's manoeuvre");
  html += "</table>\n<table>\n<tr><th>leg</th><td>time [s]</td><td>path [m]</td><td>landmark out of sight [s]</td>"
          "<td>error at the switch [m]</td></tr>\n";
  for (std::size_t leg = 0; leg < route.leg_records.size(); ++leg) {
    const LegRecord& record = route.leg_records[leg];
    html += "<tr><th>" + std::to_string(leg + 1) + "</th><td>" + number(record.time_s, "%.1f") + "</td><td>" +
            number(record.path_length_m, "%.2f") + "</td><td>" + number(record.lost_s, "%.1f") + "</td><td>" +
            number(record.switch_error_m, "%.3f") + "</td></tr>\n";
  }
  return html + "</table>\n<p>Error at the switch: the true distance from the leg's key view when the next leg "
                "began (for the last leg: at the end of the run).</p>\n";
}

}  // namespace

std::string mission_report_html(const MissionMetrics& m, const MissionReportFiles& files) {
  const std::string title = "vsnav run: " + escape(m.scenario.empty() ? std::string("mission") : m.scenario);
  std::string html = html_text::page_start(title);
  html += std::string("<p class=\"verdict ") + (m.success ? "success\">SUCCESS" : "failure\">FAILED") +
          (m.failure_reason.empty() ? "" : ": " + escape(m.failure_reason)) + "</p>\n";
  html += "<p>method <code>" + escape(m.method) + "</code>, seed " + std::to_string(m.seed) + ", vsnav " +
          escape(m.version) + "</p>\n";
  html += "<h2>Metrics</h2>\n<table>\n<tr><th>key</th><td>value</td><td>meaning</td></tr>\n";
  html += row("success", m.success ? "true" : "false", "stopped at the goal within tolerance, no collision");
  html += row("collided", m.collided ? "true" : "false", "touched a wall or an obstacle");
  html += row("min_clearance_m", number(m.min_clearance_m), "least gap between the robot and any surface [m]");
  html += row("final_position_error_m", number(m.final_position_error_m, "%.4f"), "distance from the goal [m]");
  html += row("final_heading_error_deg", number(m.final_heading_error_deg, "%.2f"), "heading error at the end [deg]");
  html += row("duration_s", number(m.duration_s, "%.2f"), "simulated time [s]");
  html += row("path_length_m", number(m.path_length_m), "length of the true path [m]");
  html += row("shortest_path_m", m.shortest_path_m ? number(*m.shortest_path_m) : "—",
              "shortest collision-free path for the robot's radius [m]");
  html += row("path_length_ratio", m.path_length_ratio ? number(*m.path_length_ratio) : "—",
              "path length / shortest path");
  html += row("target_lost_s", number(m.target_lost_s, "%.2f"), "time with the target out of sight [s]");
  html += row("reacquisitions", std::to_string(m.reacquisitions), "times the target was tracked again after a loss");
  html += row("stops_for_recognition", std::to_string(m.stops_for_recognition),
              "times the robot stopped to recognise the target");
  html += row("stereo_fallbacks", std::to_string(m.stereo_fallbacks),
              "stereo pairs the visual odometry could not measure (wheel odometry instead)");
  html += row("blind_motion_m", number(m.blind_motion_m),
              "distance driven with the robot's leading edge where the laser had not looked [m]");
  html += row("real_time_factor", number(m.real_time_factor, "%.1f"), "simulated time / wall-clock time");
  html += "</table>\n";
  if (m.route) {
    html += route_section(*m.route);
  }
  html += "<h2>Behaviours</h2>\n<table>\n<tr><th>t [s]</th><td>behaviour</td></tr>\n";
  for (const BehaviorChange& change : m.behaviors) {
    html += "<tr><th>" + number(change.t, "%.2f") + "</th><td>" + escape(change.name) + "</td></tr>\n";
  }
  html += "</table>\n";
  if (!files.map.empty()) {
    html += "<h2>Map</h2>\n<p>True path coloured by behaviour, the navigator's estimate dashed grey, obstacle "
            "B-splines and the virtual target in orange at the changes of behaviour.</p>\n<img src=\"" +
            escape(files.map) + "\" alt=\"map\">\n";
  }
  if (!files.timeseries.empty()) {
    html += "<h2>Time series</h2>\n<img src=\"" + escape(files.timeseries) + "\" alt=\"time series\">\n";
  }
  if (!files.video.empty()) {
    html += "<h2>Camera</h2>\n<p>Tracked target in green, virtual target in orange.</p>\n<video controls src=\"" +
            escape(files.video) + "\"></video>\n";
  }
  html += "<h2>Data</h2>\n<ul>\n";
  for (const std::string& file : {files.trajectory, files.metrics}) {
    if (!file.empty()) {
      html += "<li><a href=\"" + escape(file) + "\">" + escape(file) + "</a></li>\n";
    }
  }
  html += "</ul>\n</body>\n</html>\n";
  return html;
}

void write_mission_report(const MissionMetrics& metrics, const MissionReportFiles& files,
                          const std::filesystem::path& path) {
  write_text_file(path, mission_report_html(metrics, files));
}

}  // namespace vsnav::report
