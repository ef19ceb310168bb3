// vsnav replay FILE.bag [--reference IMAGE --corners x1,y1,...,x4,y4] [--out DIR] [--scenario FILE] [--config FILE]
//              [--set KEY=VALUE]... [--image-topic T] [--scan-topic T] [--odom-topic T] [--camera-info-topic T]
// A recorded bag (a real robot's, or `vsnav run --bag`'s) through the navigator offline, open loop: what the robot
// would have commanded and what it perceived, tick by tick (ros/src/bag_replay.cpp does the work).

#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "corners_option.hpp"
#include "number_format.hpp"
#include "scenario_lookup.hpp"
#include "vsnav/experiments/mission_setup.hpp"
#include "vsnav_ros/bag_files.hpp"

namespace vsnav::cli {

namespace {

struct ReplayCommandOptions {
  std::string bag;
  std::string reference;
  std::string corners;
  std::string out;
  std::string scenario;
  std::string config;
  std::vector<std::string> settings;
  ros_adapter::BagTopics topics;
};

int run_replay(const ReplayCommandOptions& o) {
  ros_adapter::ReplayOptions options;
  options.bag = o.bag;
  options.topics = o.topics;
  options.out_dir = o.out.empty() ? std::filesystem::path("out") / ("replay_" + options.bag.stem().string())
                                  : std::filesystem::path(o.out);
  if (!o.reference.empty()) {
    options.reference_image = o.reference;
  }
  if (!o.corners.empty()) {
    options.reference_corners = parse_corners(o.corners);
  }
  const std::optional<std::filesystem::path> config =
      o.config.empty() ? std::nullopt : std::optional<std::filesystem::path>(o.config);
  if (!o.scenario.empty()) {
    // The navigator exactly as `vsnav run SCENARIO` configured it (its navigator: section, its robot's limits),
    // and the world for the map, the clearance and the verdict.
    experiments::MissionSetup setup = experiments::load_mission_setup(find_scenario_file(o.scenario), o.settings, config);
    options.config = setup.config;
    options.scenario = std::move(setup.scenario);
  } else {
    options.config = config ? navigation::load_navigator_config(*config) : navigation::NavigatorConfig{};
    options.config = navigation::apply_overrides(options.config, o.settings);
  }
  const ros_adapter::ReplaySummary summary = ros_adapter::replay_bag(options);
  const report::ReplayMetrics& m = summary.metrics;
  std::cout << "vsnav replay: " << options.bag.string() << "\n";
  std::cout << "  " << m.ticks << " tick(s) over " << format("%.1f", m.duration_s) << " s, navigator "
            << m.facts.final_state << (m.facts.failure_reason.empty() ? "" : " (" + m.facts.failure_reason + ")")
            << "; target out of sight " << format("%.1f", m.target_lost_s) << " s, " << m.facts.stops_for_recognition
            << " stop(s) to recognise it\n";
  if (m.facts.recorded_commands > 0) {
    std::cout << "  against the " << m.facts.recorded_commands << " recorded cmd_vel: max |Δυ| "
              << format("%.4f", m.facts.max_linear_difference_mps) << " m/s, max |Δω| "
              << format("%.4f", m.facts.max_angular_difference_radps) << " rad/s\n";
  } else {
    std::cout << "  no recorded cmd_vel at the images' times to compare with\n";
  }
  if (!m.facts.ground_truth) {
    std::cout << "  no ground truth on " << options.topics.ground_truth << ": where the robot really was is unknown\n";
  } else if (m.final_position_error_m) {
    std::cout << "  ground truth: path " << format("%.2f", m.path_length_m.value_or(0.0)) << " m, final error "
              << format("%.3f", *m.final_position_error_m) << " m / " << format("%.2f", *m.final_heading_error_deg)
              << " deg" << (m.success ? (*m.success ? ", success" : ", FAILED") : "") << "\n";
  }
  std::cout << "  behaviours:";
  for (std::size_t i = 0; i < m.behaviors.size(); ++i) {
    std::cout << (i == 0 ? " " : " → ") << m.behaviors[i].name << " " << format("%.1f", m.behaviors[i].t) << " s";
  }
  std::cout << "\n  wrote " << options.out_dir.string() << "/:";
  for (const std::filesystem::path& file : summary.files) {
    std::cout << " " << file.filename().string();
  }
  std::cout << "\n";
  return kExitSuccess;
}

}  // namespace

void add_replay_command(CLI::App& app, Dispatch& dispatch) {
  auto options = std::make_shared<ReplayCommandOptions>();
  CLI::App* replay = app.add_subcommand(
      "replay",
      "Feed a recorded ROS bag (a real robot's, or vsnav run --bag's) through the navigator offline, open loop, and "
      "write what it would have commanded and perceived, as vsnav run writes a mission: metrics.json, "
      "trajectory.csv, timeseries.png, report.html, map.png/.svg with --scenario, and commands.csv (replayed and "
      "recorded cmd_vel). Ground-truth metrics (path, final errors; clearance and verdict with --scenario) only "
      "when the bag has a ground truth. Needs vsnav built with ROS (docs/ros.md)");
  replay->add_option("bag", options->bag, "The bag file")->required();
  replay->add_option("--reference", options->reference,
                     "Reference image (the camera's view at the goal); default: the bag's /vsnav/reference_image");
  replay->add_option("--corners", options->corners,
                     "The poster's corners in the reference image, x1,y1,...,x4,y4 [px] (top-left, top-right, "
                     "bottom-right, bottom-left); needed with --reference");
  replay->add_option("--out", options->out, "Output folder (default out/replay_<bag name>)");
  replay->add_option("--scenario", options->scenario,
                     "Configure the navigator as vsnav run does for this scenario (its navigator: section and "
                     "robot limits; replaying a vsnav run --bag file with it reproduces the recorded commands), and "
                     "draw map.png in its world, with the clearance and the verdict from the bag's ground truth");
  replay->add_option("--config", options->config, "Navigator parameters (YAML map, docs/navigation.md)");
  replay->add_option("--set", options->settings, "A navigator parameter KEY=VALUE (avoidance.d0=0.7). Repeatable")
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
  replay->add_option("--image-topic", options->topics.image, "Camera image topic")->capture_default_str();
  replay->add_option("--camera-info-topic", options->topics.camera_info, "camera_info topic")->capture_default_str();
  replay->add_option("--scan-topic", options->topics.scan, "Laser scan topic")->capture_default_str();
  replay->add_option("--odom-topic", options->topics.odom, "Odometry topic")->capture_default_str();
  replay->add_option("--cmd-vel-topic", options->topics.cmd_vel, "Recorded velocity commands, compared with the "
                                                                 "replay's")->capture_default_str();
  replay->add_option("--ground-truth-topic", options->topics.ground_truth,
                     "True poses, nav_msgs/Odometry in the map frame (vsnav run --bag's, or a motion-capture "
                     "system's); a topic the bag lacks means no ground truth")
      ->capture_default_str();
  replay->footer("Exit codes: 0 replayed, 2 bad bag, option or vsnav built without ROS, 3 internal error.");
  on_selected(*replay, dispatch, options, [](const ReplayCommandOptions& o) { return run_replay(o); });
}

}  // namespace vsnav::cli
