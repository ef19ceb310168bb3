// Example 3: a whole mission in the simulator, recorded as `vsnav run` records it.
//
// A small room with the poster on its far wall and a box on the straight way: the navigator recognises the
// poster, servos towards it, goes round the box (the poster may leave the field of view: it is then estimated
// from the remembered plane and the odometry), re-acquires it and stops at the pose the reference image was
// taken from. The recorder writes metrics.json, trajectory.csv, the map, the time series and report.html.

#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <vsnav/experiments/mission.hpp>
#include <vsnav/experiments/mission_recorder.hpp>
#include <vsnav/experiments/mission_setup.hpp>
#include <vsnav/sim/scenario.hpp>

int main() {
  namespace experiments = vsnav::experiments;

  const vsnav::sim::Scenario scenario = vsnav::sim::parse_scenario(R"(
name: example_mission
world:
  walls: [[[-1.0, -2.5], [7.0, -2.5], [7.0, 2.5], [-1.0, 2.5], [-1.0, -2.5]]]
  posters: [{id: goal, image: procedural:7, center: [7.0, 0.0, 1.2], facing_deg: 180}]
  obstacles: [{box: {center: [2.6, 0.0], size: [0.4, 0.6], height: 0.5}}]
robot: {start: {x: 0.5, y: 0.0, heading_deg: 0}}
mission: {landmark: goal, goal: {x: 4.8, y: 0.0, heading_deg: 0}, timeout_s: 120}
)",
                                                                   ".");
  // The navigator's configuration: its defaults, the scenario's navigator: section (none here), the method.
  const experiments::MissionSetup setup = experiments::mission_setup_for(scenario);

  const std::filesystem::path out = std::filesystem::temp_directory_path() / "vsnav_example_mission";
  experiments::MissionRecorder recorder(setup.scenario, {out, false});
  const std::uint64_t seed = 1;  // the sensor noise: the same seed gives the same run
  const experiments::MissionOutcome outcome = experiments::run_mission(
      setup.scenario, seed, setup.config,
      [&](const vsnav::navigation::TickReport& tick, const vsnav::sim::GroundTruth& truth,
          const vsnav::navigation::SensorFrame& frame) { recorder.observe(tick, truth, frame); });
  const vsnav::report::MissionMetrics metrics = recorder.finish(outcome, seed, setup.method);

  std::cout << std::fixed << std::setprecision(3);
  std::cout << "result: " << experiments::to_string(outcome.result) << " (" << outcome.reason << ")\n"
            << "final position error " << metrics.final_position_error_m << " m, heading error "
            << metrics.final_heading_error_deg << " deg\n"
            << "path " << metrics.path_length_m << " m, " << metrics.target_lost_s << " s without the target, "
            << metrics.reacquisitions << " re-acquisition(s), min clearance " << metrics.min_clearance_m << " m\n"
            << "wrote " << out.string() << "/report.html and " << recorder.files().size() - 1 << " other files\n";
  return metrics.success && !metrics.collided ? EXIT_SUCCESS : EXIT_FAILURE;
}
