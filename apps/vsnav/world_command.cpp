// vsnav world (SCENARIO.yaml | --random SEED [--layout L]) [--out FILE] [--camera-at POSE | --scan-at POSE]
//             [--sensor-noise [--seed N]] [--save-scenario FILE]
// Checks a scenario by eye: its map, the camera's view or a laser scan from a robot pose.

#include <opencv2/imgcodecs.hpp>
#include <iostream>
#include <optional>
#include <random>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/report/world_plot.hpp"
#include "vsnav/sim/camera_renderer.hpp"
#include "vsnav/sim/indoor_scenarios.hpp"
#include "vsnav/sim/laser_simulator.hpp"
#include "vsnav/sim/scenario.hpp"
#include "vsnav/sim/scenario_generator.hpp"

namespace vsnav::cli {

namespace {

struct WorldOptions {
  std::string scenario;
  std::string out;
  std::string camera_at;
  std::string scan_at;
  std::uint64_t seed = 0;
  bool sensor_noise = false;
  std::optional<std::uint64_t> random;
  std::string layout;
  std::string save_scenario;
};

// "X,Y,HEADING_DEG" in metres and degrees, or the words start / goal.
geometry::Pose2 parse_pose(const std::string& text, const std::string& option, const sim::Scenario& scenario) {
  if (text == "start") {
    return scenario.robot.start;
  }
  if (text == "goal") {
    return scenario.mission.goal;
  }
  std::istringstream in(text);
  double x = 0.0, y = 0.0, heading_deg = 0.0;
  char comma1 = 0, comma2 = 0;
  if (!(in >> x >> comma1 >> y >> comma2 >> heading_deg) || comma1 != ',' || comma2 != ',' || !in.eof()) {
    throw InputError(option + ": expected X,Y,HEADING_DEG (metres, metres, degrees) or start or goal, got '" + text +
                     "'");
  }
  return {x, y, geometry::wrap_angle(geometry::deg_to_rad(heading_deg))};
}

int run_world(const WorldOptions& options) {
  if (!options.camera_at.empty() && !options.scan_at.empty()) {
    throw InputError("--camera-at and --scan-at: give one of them per call (each writes its own --out file)");
  }
  if (options.scenario.empty() == !options.random.has_value()) {
    throw InputError("give either a SCENARIO file or --random SEED (run 'vsnav world --help')");
  }
  if (!options.layout.empty() && !options.random) {
    throw InputError("--layout: only with --random SEED");
  }
  const sim::Scenario scenario =
      options.random ? sim::generate_random_scenario(*options.random, options.layout.empty() ? "room" : options.layout)
                     : sim::load_scenario(options.scenario);
  if (!options.save_scenario.empty()) {
    sim::save_scenario(scenario, options.save_scenario);
    std::cout << "wrote " << options.save_scenario << " (scenario " << scenario.name << ")\n";
  }
  if (!options.camera_at.empty()) {
    const geometry::Pose2 pose = parse_pose(options.camera_at, "--camera-at", scenario);
    const std::string out = options.out.empty() ? "view.png" : options.out;
    const sim::CameraRenderer renderer(scenario.world, scenario.sensors.camera.pinhole());
    cv::Mat image = renderer.render(sim::camera_pose_on_robot(pose, scenario.sensors.camera.mount));
    if (options.sensor_noise) {
      std::mt19937_64 rng(options.seed);
      sim::apply_camera_effects(image, scenario.sensors.camera, 0.0, rng);
    }
    if (!cv::imwrite(out, image)) {
      throw InputError("--out: cannot write the image '" + out + "' (use a .png or .jpg path in a writable folder)");
    }
    std::cout << "wrote " << out << " (camera view, " << image.cols << " x " << image.rows << " px)\n";
    return kExitSuccess;
  }
  if (!options.scan_at.empty()) {
    const geometry::Pose2 pose = parse_pose(options.scan_at, "--scan-at", scenario);
    const std::string out = options.out.empty() ? "scan.png" : options.out;
    const sim::LaserRayCaster caster(scenario.world, scenario.sensors.laser);
    sim::LaserConfig laser = scenario.sensors.laser;
    if (!options.sensor_noise) {
      laser.range_sigma = 0.0;
      laser.outlier_rate = 0.0;
    }
    std::mt19937_64 rng(options.seed);
    const auto scan = sim::make_scan(caster.cast(pose * laser.mount.robot_T_sensor()), laser, 0.0, rng);
    report::save_scan_plot(scenario, scan, pose, out);
    std::cout << "wrote " << out << " (laser scan, " << scan.ranges.size() << " beams)\n";
    return kExitSuccess;
  }
  const std::string out = options.out.empty() ? "map.png" : options.out;
  report::save_world_map(scenario, out);
  std::cout << "wrote " << out << " (map of " << scenario.name << ")\n";
  return kExitSuccess;
}

}  // namespace

void add_world_command(CLI::App& app, Dispatch& dispatch) {
  auto options = std::make_shared<WorldOptions>();
  CLI::App* world = app.add_subcommand(
      "world", "Check a scenario by eye: draw its map, render the camera's view or plot a laser scan");
  world->add_option("scenario", options->scenario, "Scenario file (YAML, see docs/sim.md)");
  world->add_option("--random", options->random,
                    "Instead of a file: the random scenario of this seed (generate_scenario, docs/sim.md)");
  world->add_option("--layout", options->layout,
                    "With --random: room (default: obstacles in the way in one room), corridor, doorway, office "
                    "(docs/sim.md, \"Indoor scenarios\"), route (a route of key views across rooms, \"Random "
                    "routes\") or people (the room of that seed with people walking, \"People walking\")");
  world->add_option("--save-scenario", options->save_scenario,
                    "Also write the scenario as a YAML file (e.g. to keep a --random one)");
  world->add_option("--out", options->out,
                    "Output file: the map (.png/.svg/.pdf, default map.png), the camera view (.png, default "
                    "view.png) or the scan plot (default scan.png)");
  world->add_option("--camera-at", options->camera_at,
                    "Render the camera's view with the robot at X,Y,HEADING_DEG (m, m, deg), or at start or goal");
  world->add_option("--scan-at", options->scan_at,
                    "Plot a laser scan taken with the robot at X,Y,HEADING_DEG (m, m, deg), or at start or goal");
  world->add_flag("--sensor-noise", options->sensor_noise,
                  "Add the scenario's sensor noise (pixel noise, range noise and outliers); off by default");
  world->add_option("--seed", options->seed, "Seed of the sensor noise (with --sensor-noise)");
  world->footer("Exit codes: 0 success, 2 bad scenario file or option (the message names the key).");
  on_selected(*world, dispatch, options, [](const WorldOptions& o) { return run_world(o); });
}

}  // namespace vsnav::cli
