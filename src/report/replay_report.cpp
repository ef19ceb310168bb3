#include "vsnav/report/replay_report.hpp"

#include <fstream>

#include "html_text.hpp"
#include "vsnav/error.hpp"
#include "vsnav/version.hpp"
#include "text_file.hpp"

namespace vsnav::report {

namespace {

using html_text::escape;
using html_text::number;
using html_text::row;

std::string optional_number(const std::optional<double>& value, const char* format) {
  return value ? number(*value, format) : "—";
}

}  // namespace

std::string replay_report_html(const ReplayMetrics& m, const ReplayReportFiles& files) {
  const ReplayFacts& f = m.facts;
  std::string html = html_text::page_start("vsnav replay: " + escape(f.bag));
  // The verdict is the navigator's: open loop, the robot went where the bag says whatever it commanded.
  const std::string state_class = f.final_state == "reached" ? "success" : f.final_state == "failed" ? "failure"
                                                                                                      : "neutral";
  html += "<p class=\"verdict " + state_class + "\">navigator " + escape(f.final_state) +
          (f.failure_reason.empty() ? "" : ": " + escape(f.failure_reason)) + "</p>\n";
  html += "<p>Open loop: the robot moved as recorded; this is what the navigator would have commanded and what it "
          "perceived. " +
          std::string(f.scenario.empty() ? "No scenario" : "Scenario <code>" + escape(f.scenario) + "</code>") +
          ", vsnav " + escape(std::string(vsnav::version)) + ".</p>\n";

  html += "<h2>The navigator</h2>\n<table>\n<tr><th>key</th><td>value</td><td>meaning</td></tr>\n";
  html += row("ticks", std::to_string(m.ticks), "navigator ticks, one per image");
  html += row("duration_s", number(m.duration_s, "%.2f"), "first image to last [s]");
  html += row("target_lost_s", number(m.target_lost_s, "%.2f"), "time with the target out of sight [s]");
  html += row("reacquisitions", std::to_string(m.reacquisitions), "times the target was tracked again after a loss");
  html += row("stops_for_recognition", std::to_string(f.stops_for_recognition),
              "times the robot stopped to recognise the target");
  html += row("max_linear_mps", number(m.max_linear_mps), "largest commanded υ [m/s]");
  html += row("mean_linear_mps", number(m.mean_linear_mps), "commanded υ averaged over time [m/s]");
  html += row("max_abs_angular_radps", number(m.max_abs_angular_radps), "largest commanded |ω| [rad/s]");
  html += row("stopped_s", number(m.stopped_s, "%.2f"), "time with a zero command [s]");
  html += row("max_lambda", number(m.max_lambda), "largest weight λ of the avoidance task");
  html += row("avoiding_s", number(m.avoiding_s, "%.2f"), "time with λ &gt; 0 [s]");
  html += row("odometry_path_length_m", number(m.odometry_path_length_m), "path length in the bag's odometry [m]");
  html += row("recorded_commands", std::to_string(f.recorded_commands), "recorded cmd_vel at the images' times");
  html += row("max_linear_difference_mps", number(f.max_linear_difference_mps, "%.5f"),
              "largest |υ replayed − υ recorded| [m/s]");
  html += row("max_angular_difference_radps", number(f.max_angular_difference_radps, "%.5f"),
              "largest |ω replayed − ω recorded| [rad/s]");
  html += "</table>\n<h2>Behaviours</h2>\n<table>\n<tr><th>t [s]</th><td>behaviour</td></tr>\n";
  for (const BehaviorChange& change : m.behaviors) {
    html += "<tr><th>" + number(change.t, "%.2f") + "</th><td>" + escape(change.name) + "</td></tr>\n";
  }
  html += "</table>\n<h2>Ground truth</h2>\n";
  if (!f.ground_truth) {
    html += "<p>The bag has no ground truth: where the robot really was is not known.</p>\n";
  } else {
    html += "<table>\n<tr><th>key</th><td>value</td><td>meaning</td></tr>\n";
    html += row("path_length_m", optional_number(m.path_length_m, "%.3f"), "length of the true path [m]");
    html += row("final_position_error_m", optional_number(m.final_position_error_m, "%.4f"),
                "last true position to the goal [m] (needs the goal)");
    html += row("final_heading_error_deg", optional_number(m.final_heading_error_deg, "%.2f"),
                "last true heading to the goal's [deg] (needs the goal)");
    html += row("min_clearance_m", optional_number(m.min_clearance_m, "%.3f"),
                "least gap between the robot and any surface [m] (needs a scenario)");
    html += row("collided", m.collided ? (*m.collided ? "true" : "false") : "—",
                "touched a wall or an obstacle (needs a scenario)");
    html += row("success", m.success ? (*m.success ? "true" : "false") : "—",
                "stopped at the goal within the scenario's tolerance, no collision");
    html += "</table>\n";
  }
  if (!files.map.empty()) {
    html += "<h2>Map</h2>\n<p>The scenario's world, the robot's path (true with a ground truth, else the "
            "odometry's) coloured by the replayed behaviour.</p>\n<img src=\"" +
            escape(files.map) + "\" alt=\"map\">\n";
  }
  if (!files.timeseries.empty()) {
    html += "<h2>Time series</h2>\n<img src=\"" + escape(files.timeseries) + "\" alt=\"time series\">\n";
  }
  html += "<h2>Data</h2>\n<ul>\n";
  for (const std::string& file : {files.trajectory, files.commands, files.metrics}) {
    if (!file.empty()) {
      html += "<li><a href=\"" + escape(file) + "\">" + escape(file) + "</a></li>\n";
    }
  }
  html += "</ul>\n</body>\n</html>\n";
  return html;
}

void write_replay_report(const ReplayMetrics& metrics, const ReplayReportFiles& files,
                         const std::filesystem::path& path) {
  write_text_file(path, replay_report_html(metrics, files));
}

}  // namespace vsnav::report
