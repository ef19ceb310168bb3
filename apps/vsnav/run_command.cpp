// vsnav run [SCENARIO] [--out DIR] [--seed N] [--set KEY=VALUE]... [--config FILE] [--method NAME] [--video]
//           [--quiet] [--bag FILE.bag [--bag-compression lz4|bz2|none]]
// The main job (DESIGN.md): one mission in the simulator with the real pipeline, and everything a person needs
// to judge it: metrics.json, trajectory.csv, map.png/.svg, timeseries.png, report.html (and camera.mp4).

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "interruption.hpp"
#include "number_format.hpp"
#include "progress.hpp"
#include "scenario_lookup.hpp"
#include "vsnav/experiments/mission.hpp"
#include "vsnav/experiments/mission_recorder.hpp"
#include "vsnav/experiments/mission_setup.hpp"
#include "vsnav_ros/bag_files.hpp"

namespace vsnav::cli {

namespace {

constexpr const char* kDefaultScenario = "scenarios/thesis_experiment.yaml";

struct RunOptions {
  std::string scenario;
  std::string out;
  std::uint64_t seed = 0;
  std::vector<std::string> settings;
  std::string config;
  std::string method = "full";
  bool video = false;
  bool quiet = false;
  std::string bag;
  std::string bag_compression = "lz4";
};

void print_summary(const report::MissionMetrics& m, const experiments::MissionOutcome& outcome,
                   navigation::MotionSource motion, const std::filesystem::path& out,
                   const std::vector<std::filesystem::path>& files) {
  std::cout << "vsnav run: " << m.scenario << " (method " << m.method << ", seed " << m.seed << ")\n";
  std::cout << "  result: " << (m.success ? "SUCCESS" : m.interrupted ? "INTERRUPTED" : "FAILED") << " — "
            << outcome.reason << "\n";
  std::cout << "  final error: " << format("%.4f", m.final_position_error_m) << " m, "
            << format("%.2f", m.final_heading_error_deg) << " deg\n";
  std::cout << "  duration " << format("%.1f", m.duration_s) << " s, path " << format("%.2f", m.path_length_m) << " m";
  if (m.shortest_path_m && m.path_length_ratio) {
    std::cout << " (shortest " << format("%.2f", *m.shortest_path_m) << " m, ratio "
              << format("%.3f", *m.path_length_ratio) << ")";
  }
  std::cout << ", min clearance " << format("%.3f", m.min_clearance_m) << " m, "
            << (m.collided ? "COLLIDED" : "no collision") << ", blind motion " << format("%.3f", m.blind_motion_m)
            << " m\n";
  std::cout << "  target out of sight " << format("%.1f", m.target_lost_s) << " s, re-acquired " << m.reacquisitions
            << " time(s), stops for recognition " << m.stops_for_recognition << "\n";
  if (motion == navigation::MotionSource::stereo) {
    std::cout << "  motion: stereo visual odometry, " << m.stereo_fallbacks << " of " << outcome.ticks
              << " tick(s) on wheel odometry (pairs it could not measure)\n";
  }
  std::cout << "  behaviours:";
  for (std::size_t i = 0; i < m.behaviors.size(); ++i) {
    std::cout << (i == 0 ? " " : " → ") << m.behaviors[i].name << " " << format("%.1f", m.behaviors[i].t) << " s";
  }
  std::cout << "\n  real-time factor " << format("%.1f", m.real_time_factor) << "× (" << format("%.1f", m.duration_s)
            << " s simulated in " << format("%.2f", outcome.wall_time_s) << " s)\n";
  std::cout << "  wrote " << out.string() << "/:";
  for (const std::filesystem::path& file : files) {
    std::cout << " " << file.filename().string();
  }
  std::cout << "\n";
}

int run_run(const RunOptions& o) {
  const std::filesystem::path file = find_scenario_file(o.scenario.empty() ? kDefaultScenario : o.scenario);
  const std::optional<std::filesystem::path> config =
      o.config.empty() ? std::nullopt : std::optional<std::filesystem::path>(o.config);
  const experiments::MissionSetup setup = experiments::load_mission_setup(file, o.settings, config, o.method);
  const std::filesystem::path out = o.out.empty() ? std::filesystem::path("out") / setup.scenario.name : std::filesystem::path(o.out);

  // Outputs are written as the run goes: on SIGINT/SIGTERM the mission stops at the next tick and everything is
  // written as for an ended run, marked interrupted; on an error, trajectory.csv and metrics.json are kept.
  const Interruption interruption;
  experiments::MissionRecorder recorder(setup.scenario, {out, o.video});
  recorder.name_run(o.seed, setup.method);
  std::optional<ros_adapter::MissionBagWriter> bag;  // `--bag`: a clear error before the mission without ROS
  if (!o.bag.empty()) {
    bag.emplace(o.bag, setup.scenario, o.seed, setup.config, ros_adapter::bag_compression_named(o.bag_compression));
  }
  Progress progress("run", !o.quiet);
  progress.note(setup.scenario.name + " (" + file.string() + "), method " + setup.method + ", seed " +
                std::to_string(o.seed) + " → " + out.string() + "/");
  const Eigen::Vector2d goal = setup.scenario.mission.goal.translation();
  const double initial_distance = std::max(1e-6, (setup.scenario.robot.start.translation() - goal).norm());
  const auto observer = [&](const navigation::TickReport& tick, const sim::GroundTruth& truth,
                            const navigation::SensorFrame& frame) {
    const std::size_t before = recorder.ticks().size();
    recorder.observe(tick, truth, frame);
    if (bag) {
      bag->observe(tick, truth, frame);
    }
    const report::MissionTick& now = recorder.ticks().back();
    if (before == 0 || now.behavior != recorder.ticks()[before - 1].behavior) {
      progress.note(format("t = %6.2f s: ", now.t) + now.behavior + " (target " +
                    std::string(report::target_state_name(now.target)) + ")");
    }
    const double distance = (truth.world_T_robot.translation() - goal).norm();
    progress.status(1.0 - distance / initial_distance,
                    format("t %6.1f s  ", now.t) + now.behavior + "  " + format("%.2f m to goal", distance));
  };
  experiments::MissionOutcome outcome;
  try {
    outcome = experiments::run_mission(setup.scenario, o.seed, setup.config, observer,
                                       [] { return Interruption::requested(); });
  } catch (const std::exception& e) {
    progress.finish();
    recorder.abandon(std::string("the mission stopped on an error: ") + e.what());
    std::cerr << "vsnav run: kept " << recorder.ticks().size() << " tick(s) in " << out.string()
              << "/trajectory.csv and metrics.json (marked interrupted)\n";
    throw;
  }
  if (outcome.result == experiments::MissionResult::interrupted) {
    outcome.reason = std::string(Interruption::signal_name()) + " at t = " + format("%.2f", outcome.duration_s) +
                     " s; the outputs hold the run up to then";
  }
  const report::MissionMetrics metrics = recorder.finish(outcome, o.seed, setup.method);
  progress.finish();
  print_summary(metrics, outcome, setup.config.motion, out, recorder.files());
  if (bag) {
    bag->close();
    std::cout << "  wrote " << bag->path().string() << " (rosbag info, rqt_bag, rviz; vsnav replay)\n";
  }
  if (metrics.interrupted) {
    return Interruption::exit_code();
  }
  return metrics.success ? kExitSuccess : kExitMissionFailed;
}

}  // namespace

void add_run_command(CLI::App& app, Dispatch& dispatch) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand(
      "run",
      "The main job: drive the simulated robot to the pose of the poster's reference image, avoiding obstacles and "
      "surviving the loss of the poster from view, and write metrics.json, trajectory.csv, map.png/.svg, "
      "timeseries.png and report.html (camera.mp4 with --video)");
  run->add_option("scenario", options->scenario,
                  std::string("Scenario file (YAML, docs/sim.md), or the name of an installed one; default ") +
                      kDefaultScenario);
  run->add_option("--out", options->out, "Output folder (default out/<scenario name>)");
  run->add_option("--seed", options->seed, "Seed of the sensor noise")->capture_default_str();
  run->add_option("--set", options->settings,
                  "Change one entry of the scenario file: KEY=VALUE with KEY a key path (mission.timeout_s=30, "
                  "world.obstacles[0].box.center=[3,0]); a navigator parameter without its section "
                  "(avoidance.d0=0.7 is navigator.avoidance.d0). Repeatable")
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
  run->add_option("--config", options->config,
                  "Navigator parameters (a YAML map like the scenario's navigator: section), applied over it");
  run->add_option("--method", options->method, "Navigation method: " + experiments::method_name_list())
      ->capture_default_str();
  run->add_flag("--video", options->video, "Also write camera.mp4 (camera view, tracked target green, virtual orange)");
  run->add_flag("--quiet", options->quiet, "No progress on the console, only the summary");
  run->add_option("--bag", options->bag,
                  "Also record the mission as a ROS bag (image, camera_info, scan, odom, tf, cmd_vel, status, "
                  "markers, ground truth; docs/ros.md); needs vsnav built with ROS");
  run->add_option("--bag-compression", options->bag_compression,
                  "How --bag compresses its chunks: lz4 (fast; docs/ros.md has sizes and times), bz2 (smaller, "
                  "slower) or none")
      ->check(CLI::IsMember({"lz4", "bz2", "none"}))
      ->capture_default_str();
  run->footer("Outputs are written as the run goes: trajectory.csv row by row, metrics.json (marked "
              "\"interrupted\": true) every simulated second. SIGINT or SIGTERM stops the mission at the next tick and "
              "writes every output of the run so far, marked interrupted (a second signal ends it at once).\n"
              "Exit codes: 0 success, 1 mission failed, 2 bad scenario or option (the message names the key), "
              "3 internal error, 130/143 interrupted by SIGINT/SIGTERM.");
  on_selected(*run, dispatch, options, [](const RunOptions& o) { return run_run(o); });
}

}  // namespace vsnav::cli
