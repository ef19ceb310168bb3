// vsnav teach SCENARIO [--out DIR] [--seed N] [--set KEY=VALUE]... [--config FILE] [--quiet]
// vsnav teach --bag FILE --landmarks DIR [--landmark-size W,H] [--out DIR] [--set KEY=VALUE]... [--config FILE]
// Teaches a route (docs/navigation.md, "Teaching a route"). In the simulator: drives the scenario's teach path in its
// world without obstacles and records key views from the camera's images; writes the route folder, a map of the key
// views and a scenario that repeats the route with the obstacles (`vsnav run DIR/repeat.yaml`). From a bag recorded
// while a person drove the robot (needs ROS): the landmarks are the image files of DIR; writes the route folder and a
// map of the drive and the key views in the odometry frame.

#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "number_format.hpp"
#include "progress.hpp"
#include "scenario_lookup.hpp"
#include "vsnav/experiments/mission_setup.hpp"
#include "vsnav/experiments/route_teaching.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/navigation/route_folder.hpp"
#include "vsnav_ros/bag_files.hpp"

namespace vsnav::cli {

namespace {

constexpr const char* kRepeatFile = "repeat.yaml";

struct TeachOptions {
  std::string scenario;
  std::string out;
  std::uint64_t seed = 0;
  std::vector<std::string> settings;
  std::string config;
  bool quiet = false;
  std::string bag;
  std::string landmarks;
  std::string landmark_size;
};

// "W,H" [m], both > 0.
Eigen::Vector2d parse_landmark_size(const std::string& text) {
  std::istringstream in(text);
  double width = 0.0, height = 0.0;
  char comma = 0;
  if (!(in >> width >> comma >> height) || comma != ',' || !in.eof() || !(width > 0.0) || !(height > 0.0) ||
      !std::isfinite(width) || !std::isfinite(height)) {
    throw InputError("--landmark-size: expected W,H, two lengths > 0 in metres (e.g. 0.6,0.8), got '" + text + "'");
  }
  return {width, height};
}

int run_teach_bag(const TeachOptions& o) {
  if (!o.scenario.empty()) {
    throw InputError("--bag: give a bag or a SCENARIO, not both (a bag is taught from what it recorded)");
  }
  if (o.landmarks.empty()) {
    throw InputError("--bag needs --landmarks DIR: a folder with one image file per landmark (the printed posters)");
  }
  ros_adapter::BagTeachOptions options;
  options.bag = o.bag;
  options.landmarks = o.landmarks;
  if (!o.landmark_size.empty()) {
    options.landmark_size = parse_landmark_size(o.landmark_size);
  }
  const navigation::NavigatorConfig base =
      o.config.empty() ? navigation::NavigatorConfig{} : navigation::load_navigator_config(o.config);
  options.config = navigation::apply_overrides(base, o.settings);
  const std::filesystem::path bag(o.bag);
  const std::filesystem::path out =
      o.out.empty() ? std::filesystem::path("out") / (bag.stem().string() + "_route") : std::filesystem::path(o.out);
  const ros_adapter::BagTeachResult result = ros_adapter::teach_from_bag(options);
  navigation::save_route(result.route, out);
  const std::string title = bag.filename().string() + ": " + std::to_string(result.route.key_views.size()) +
                            " key views taught from " + std::to_string(result.images) + " images";
  experiments::save_odometry_teach_map(result.route, result.taught, result.drive, title, out / "map.png");
  experiments::save_odometry_teach_map(result.route, result.taught, result.drive, title, out / "map.svg");
  std::cout << "vsnav teach: " << o.bag << ": " << result.route.key_views.size() << " key views from " << result.images
            << " images, landmarks";
  for (const std::string& name : result.landmarks) {
    std::cout << " " << name;
  }
  std::cout << "\n";
  const std::vector<geometry::Pose2> poses = navigation::key_view_poses(result.route);
  for (std::size_t i = 0; i < result.taught.size(); ++i) {
    std::cout << "  key view " << i + 1 << ": " << result.route.key_views[i].landmark << " ("
              << navigation::to_string(result.taught[i].cause) << ") at " << format("%.2f", poses[i].x) << ", "
              << format("%.2f", poses[i].y) << " m, " << format("%.1f", geometry::rad_to_deg(poses[i].theta))
              << " deg by odometry from the start; landmark " << format("%.0f", result.taught[i].area_px) << " px²\n";
  }
  std::cout << "  wrote " << out.string() << "/: " << navigation::kRouteFileName << ", "
            << result.route.key_views.size()
            << " key images, map.png, map.svg (on a robot: roslaunch vsnav vsnav.launch route:=" << out.string()
            << ")\n";
  return kExitSuccess;
}

void print_key_views(const experiments::TeachRun& run, const geometry::Pose2& world_T_start) {
  const std::vector<geometry::Pose2> by_odometry = navigation::key_view_poses(run.route);
  for (std::size_t i = 0; i < run.taught.size(); ++i) {
    const geometry::Pose2& truth = run.world_T_keys[i];
    const geometry::Pose2 odometry = world_T_start * by_odometry[i];
    std::cout << "  key view " << i + 1 << ": " << run.route.key_views[i].landmark << " ("
              << navigation::to_string(run.taught[i].cause) << ") at " << format("%.2f", truth.x) << ", "
              << format("%.2f", truth.y) << " m, " << format("%.1f", geometry::rad_to_deg(truth.theta))
              << " deg; odometry " << format("%.3f", (odometry.translation() - truth.translation()).norm())
              << " m off; landmark " << format("%.0f", run.taught[i].area_px) << " px²\n";
  }
}

int run_teach(const TeachOptions& o) {
  if (!o.bag.empty()) {
    return run_teach_bag(o);
  }
  if (!o.landmarks.empty() || !o.landmark_size.empty()) {
    throw InputError("--landmarks and --landmark-size: only with --bag (in the simulator every poster is a landmark)");
  }
  if (o.scenario.empty()) {
    throw InputError(
        "give a SCENARIO with a mission.teach_path, or --bag FILE --landmarks DIR (run 'vsnav teach "
        "--help')");
  }
  const std::filesystem::path file = find_scenario_file(o.scenario);
  const std::optional<std::filesystem::path> config =
      o.config.empty() ? std::nullopt : std::optional<std::filesystem::path>(o.config);
  const experiments::MissionSetup setup = experiments::load_mission_setup(file, o.settings, config);
  const std::filesystem::path out =
      o.out.empty() ? std::filesystem::path("out") / (setup.scenario.name + "_route") : std::filesystem::path(o.out);

  Progress progress("teach", !o.quiet);
  progress.note(setup.scenario.name + " (" + file.string() + "), seed " + std::to_string(o.seed) + " → " +
                out.string() + "/");
  std::size_t shown_key_views = 0;
  const experiments::TeachRun run =
      experiments::teach_route(setup.scenario, o.seed, setup.config, [&](double t, std::size_t key_views) {
        if (key_views != shown_key_views) {
          progress.note(format("t = %6.2f s: ", t) + std::to_string(key_views) + " key view(s)");
          shown_key_views = key_views;
        }
        progress.status(std::min(1.0, t / setup.scenario.mission.timeout_s), format("t %6.1f s", t));
      });
  progress.finish();

  navigation::save_route(run.route, out);
  const sim::Scenario repeat =
      experiments::repeat_scenario(setup.scenario, run, ".", file.has_parent_path() ? file.parent_path() : ".", out);
  sim::save_scenario(repeat, out / kRepeatFile);
  experiments::save_teach_map(setup.scenario, run, out / "map.png");
  experiments::save_teach_map(setup.scenario, run, out / "map.svg");

  std::cout << "vsnav teach: " << setup.scenario.name << " (seed " << o.seed << "): " << run.route.key_views.size()
            << " key views from " << run.images << " images, " << format("%.1f", run.duration_s) << " s of driving\n";
  print_key_views(run, setup.scenario.robot.start);
  std::cout << "  wrote " << out.string() << "/: " << navigation::kRouteFileName << ", " << run.route.key_views.size()
            << " key images, map.png, map.svg, " << kRepeatFile << "\n";
  std::cout << "  repeat it: vsnav run " << (out / kRepeatFile).string() << "\n";
  return kExitSuccess;
}

}  // namespace

void add_teach_command(CLI::App& app, Dispatch& dispatch) {
  auto options = std::make_shared<TeachOptions>();
  CLI::App* teach = app.add_subcommand(
      "teach",
      "Teach a route of key views: drive the scenario's mission.teach_path in its world without obstacles, record "
      "key views from the camera's images, and write the route folder, map.png/.svg and repeat.yaml (the route "
      "repeated in the world with its obstacles: vsnav run DIR/repeat.yaml)");
  teach->add_option("scenario", options->scenario,
                    "Scenario file with a mission.teach_path (YAML, docs/sim.md), or the name of an installed one");
  teach->add_option("--out", options->out, "Route folder to write (default out/<scenario name>_route)");
  teach->add_option("--seed", options->seed, "Seed of the sensor noise while teaching")->capture_default_str();
  teach
      ->add_option("--set", options->settings,
                   "Change one entry of the scenario file: KEY=VALUE with KEY a key path; a navigator parameter "
                   "without its section (teach.area_growth=3 is navigator.teach.area_growth). Repeatable")
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
  teach->add_option("--config", options->config,
                    "Navigator parameters (teach.*, tracker.*; a YAML map like the scenario's navigator: section)");
  teach->add_flag("--quiet", options->quiet, "No progress on the console, only the summary");
  teach->add_option("--bag", options->bag,
                    "Instead of a scenario: a ROS bag recorded while a person drove the robot along the route (camera "
                    "images, camera_info, odometry; docs/ros.md); needs vsnav built with ROS");
  teach->add_option("--landmarks", options->landmarks,
                    "With --bag: a folder of image files, each one landmark's picture (the printed poster), named by "
                    "its file name");
  teach->add_option("--landmark-size", options->landmark_size,
                    "With --bag: W,H [m] of the landmarks that DIR/sizes.yaml (name: [W, H]) leaves out; known sizes let PnP "
                    "give the key views' poses in metres");
  teach->footer(
      "A key view is recorded when the current landmark (the largest wholly in view) has grown to "
      "teach.area_growth times its area at its previous key view, is about to leave the view, or another "
      "landmark becomes larger; the end of the drive is the goal. Exit codes: 0 taught, 2 bad scenario or "
      "option, or a drive that touches a wall, does not end in time or sees too few landmarks (the "
      "message says which), 3 internal error.");
  on_selected(*teach, dispatch, options, [](const TeachOptions& o) { return run_teach(o); });
}

}  // namespace vsnav::cli
