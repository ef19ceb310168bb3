// `vsnav laser SCAN_FILE [--out DIR] [--json]`: runs the obstacle pipeline of THESIS §4 on every scan of a
// CSV or YAML file and writes, per scan, the obstacles as JSON and a drawing like the thesis's Figs 2.4–2.11.

#include <array>
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "vsnav/error.hpp"
#include "vsnav/laser/obstacle_model.hpp"
#include "vsnav/laser/scan_file.hpp"
#include "vsnav/report/laser_plot.hpp"

namespace vsnav::cli {

namespace {

struct LaserOptions {
  std::string scan_file;
  std::string out_dir = "out/laser";
  bool json = false;
  bool no_plot = false;
  std::vector<double> laser_pose{0.0, 0.0, 0.0};
  std::vector<double> envelopes{laser::EnvelopeDistances{}.inner, laser::EnvelopeDistances{}.outer};
  std::vector<std::string> settings;
};

nlohmann::json points_json(std::span<const Eigen::Vector2d> points) {
  nlohmann::json array = nlohmann::json::array();
  for (const Eigen::Vector2d& p : points) {
    array.push_back({p.x(), p.y()});
  }
  return array;
}

nlohmann::json scan_json(std::size_t index, const laser::LaserScan& scan, const laser::ObstacleModel& model) {
  nlohmann::json obstacles = nlohmann::json::array();
  for (std::size_t o = 0; o < model.size(); ++o) {
    obstacles.push_back({{"points", points_json(model.points(o))},
                         {"chain", points_json(model.chain(o))},
                         {"convex_chain", points_json(model.convex_chain(o))},
                         {"spline_control_points", points_json(model.spline_control_points(o))},
                         {"boundary_length_m", model.boundary(o).length()}});
  }
  const geometry::Pose2& pose = model.robot_T_laser();
  return {{"scan", index},
          {"stamp", scan.stamp},
          {"frame", "robot"},
          {"robot_T_laser", {{"x", pose.x}, {"y", pose.y}, {"theta", pose.theta}}},
          {"beams", scan.ranges.size()},
          {"valid_points", model.valid_points().size()},
          {"filtered_points", model.filtered_points().size()},
          {"obstacles", std::move(obstacles)}};
}

laser::ObstacleModelParams params_from(const std::vector<std::string>& settings) {
  laser::ObstacleModelParams params;
  for (const std::string& setting : settings) {
    const auto equals = setting.find('=');
    if (equals == std::string::npos) {
      throw InputError("--set " + setting + ": expected key=value, e.g. --set merge.large_gap_distance=0.3");
    }
    laser::set_parameter(params, std::string_view(setting).substr(0, equals), std::string_view(setting).substr(equals + 1));
  }
  return params;
}

std::string scan_name(std::size_t index) {
  std::array<char, 32> name{};
  std::snprintf(name.data(), name.size(), "scan_%04zu", index);
  return name.data();
}

int run_laser(const LaserOptions& options) {
  const geometry::Pose2 robot_T_laser{options.laser_pose[0], options.laser_pose[1], options.laser_pose[2]};
  laser::ObstacleModel model(params_from(options.settings), robot_T_laser);
  report::LaserPlotOptions plot_options;
  plot_options.envelopes = {options.envelopes[0], options.envelopes[1]};
  laser::validate(plot_options.envelopes);
  const std::vector<laser::LaserScan> scans = laser::read_scan_file(options.scan_file);
  const std::filesystem::path out_dir(options.out_dir);
  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error) {
    throw InputError("cannot create the output directory " + out_dir.string() + " (" + error.message() + ")");
  }
  nlohmann::json all = nlohmann::json::array();
  for (std::size_t i = 0; i < scans.size(); ++i) {
    model.update(scans[i]);
    const nlohmann::json document = scan_json(i, scans[i], model);
    const std::filesystem::path json_path = out_dir / (scan_name(i) + ".json");
    std::ofstream json_file(json_path);
    json_file << document.dump(1) << "\n";
    if (!json_file) {
      throw InputError("cannot write " + json_path.string());
    }
    std::string written = json_path.string();
    if (!options.no_plot) {
      const std::filesystem::path png_path = out_dir / (scan_name(i) + ".png");
      report::save_laser_figure(model, png_path,
                                options.scan_file + " — scan " + std::to_string(i) + ", " +
                                    std::to_string(model.size()) + " obstacle(s)",
                                plot_options);
      written += ", " + png_path.string();
    }
    if (options.json) {
      all.push_back(document);
    } else {
      std::printf("scan %zu (t = %.3f s): %zu beams, %zu valid, %zu kept, %zu obstacle(s) -> %s\n", i, scans[i].stamp,
                  scans[i].ranges.size(), model.valid_points().size(), model.filtered_points().size(), model.size(),
                  written.c_str());
    }
  }
  if (options.json) {
    std::cout << nlohmann::json{{"scans", std::move(all)}}.dump(1) << "\n";
  }
  return kExitSuccess;
}

}  // namespace

void add_laser_command(CLI::App& app, Dispatch& dispatch) {
  auto options = std::make_shared<LaserOptions>();
  CLI::App* command = app.add_subcommand(
      "laser",
      "Detect obstacles in 2-D laser scans (THESIS §4): drop invalid and isolated returns, segment, merge, "
      "fit polygonal and convex chains and B-spline boundaries. Writes scan_NNNN.json (obstacles with points, "
      "chain, convex_chain, spline_control_points; robot frame, metres) and scan_NNNN.png per scan.");
  command->add_option("SCAN_FILE", options->scan_file,
                      "scans as .csv (one per line: stamp, angle_min, angle_increment, range_min, range_max, "
                      "ranges...) or .yaml/.yml (sensor_msgs/LaserScan fields; one scan, a list, or rostopic echo "
                      "documents)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--out", options->out_dir, "directory for the per-scan files")->capture_default_str();
  command->add_flag("--json", options->json, "print every scan's result as one JSON document on stdout");
  command->add_flag("--no-plot", options->no_plot, "write only the JSON files (faster for long logs)");
  command
      ->add_option("--laser-pose", options->laser_pose,
                   "mounting pose of the laser on the robot, X,Y,THETA [m, m, rad] (default 0,0,0)")
      ->expected(3)
      ->delimiter(',');
  command
      ->add_option("--envelopes", options->envelopes,
                   "distances d0,d+ [m] of the envelopes drawn round each boundary (THESIS §5; default 0.6,1.1: "
                   "the navigator's avoidance.d0, avoidance.d_plus)")
      ->expected(2)
      ->delimiter(',');
  command
      ->add_option("--set", options->settings,
                   "override a pipeline parameter, key=value (repeatable), e.g. merge.large_gap_distance=0.3; "
                   "keys and defaults: docs/laser.md")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  on_selected(*command, dispatch, options, [](const LaserOptions& o) { return run_laser(o); });
}

}  // namespace vsnav::cli
