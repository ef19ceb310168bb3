#pragma once

// The simulated mission: the simulator and the navigator joined in a closed loop, with the real pipeline on
// both sides (rendered images, ray-cast scans, drifting odometry in; velocity commands out). One tick per
// camera frame.

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "vsnav/laser/laser_scan.hpp"
#include "vsnav/navigation/mission_target.hpp"
#include "vsnav/navigation/route.hpp"
#include "vsnav/navigation/navigator_config.hpp"
#include "vsnav/navigation/sensor_frame.hpp"
#include "vsnav/navigation/tick_report.hpp"
#include "vsnav/sim/scenario.hpp"
#include "vsnav/sim/simulation.hpp"

namespace vsnav::experiments {

/// A simulated scan as the navigator takes it (laser::LaserScan): the same stamp, sweep, limits and ranges.
laser::LaserScan to_laser_scan(const sim::SimulatedScan& simulated);

enum class MissionResult {
  success,    //!< the navigator stopped at the goal
  collided,   //!< the robot touched a wall or an obstacle
  timed_out,  //!< the scenario's mission.timeout_s passed first
  failed,     //!< the navigator gave up, or stopped away from the true goal (MissionOutcome::reason says why)
  interrupted,  //!< stopped from outside (a signal) before it ended
};

/// "success", "collided", "timed-out", "failed", "interrupted".
std::string_view to_string(MissionResult result);

struct MissionOutcome {
  MissionResult result = MissionResult::failed;
  std::string reason;                  //!< why, in words (the navigator's failure reason, or what ended the run)
  double final_position_error_m = 0.0;  //!< [m] true robot position at the end to the scenario's goal
  double final_heading_error_deg = 0.0; //!< [deg] |true heading − goal heading| at the end
  double duration_s = 0.0;             //!< [s] simulated time of the mission
  double wall_time_s = 0.0;            //!< [s] real time the loop took (rendering included)
  int ticks = 0;                       //!< navigator ticks
  int stops_for_recognition = 0;       //!< the navigator's count
  int reacquisitions = 0;              //!< the navigator's count
  int stereo_fallbacks = 0;            //!< ticks whose stereo pair gave no motion (wheel odometry instead)

  /// Simulated over real time: > 1 is faster than real time.
  double real_time_factor() const { return wall_time_s > 0.0 ? duration_s / wall_time_s : 0.0; }
};

/// Called after every tick with what the navigator reported, what was true then, and the frame the navigator
/// read (its image is the noisy one it saw; the frame lives for the call only, and its images' memory is
/// reused by the simulator unless the observer keeps a reference).
using MissionObserver =
    std::function<void(const navigation::TickReport&, const sim::GroundTruth&, const navigation::SensorFrame&)>;

/// The mission's target for a simulation: the noise-free view at the scenario's goal as the reference image,
/// the landmark's true corners in it, the camera and laser mounts, the poster's size and the stereo baseline.
navigation::MissionTarget mission_target(const sim::Simulation& simulation);

/// The route of a scenario's `mission.route` for a simulation: at each key view the noise-free view from its pose
/// and its poster's true corners and size; the first key view's pose from the robot's start, each next one's from
/// the key view before (exact: what a perfect odometry would have taught). Empty for a mission to one goal. Throws
/// ConfigError naming `mission.route[i].goal` when its poster is not wholly in view from there.
navigation::Route mission_route(const sim::Simulation& simulation);

/// The route a scenario repeats: the taught one in its `mission.route_file` (load_route's errors; ConfigError at
/// `mission.route` when the true key views given with it are not one per taught key view), else mission_route.
navigation::Route scenario_route(const sim::Simulation& simulation);

/// Whether the scenario's mission is a route (`mission.route` or `mission.route_file`).
bool is_route(const sim::Scenario& scenario);

/// The navigator's configuration for a scenario: `base` with the scenario's `navigator:` section applied,
/// and the robot's body (radius, speed and turn-rate limits) taken from the scenario. Throws ConfigError.
navigation::NavigatorConfig navigator_config_for(const sim::Scenario& scenario,
                                                 const navigation::NavigatorConfig& base = {});

/// Asked after every tick; true stops the mission as MissionResult::interrupted (a SIGINT, say).
using StopRequest = std::function<bool()>;

/// Runs the mission of `scenario` with noise streams from `seed` and the navigator configured by `config`
/// (the scenario's `navigator:` section is NOT applied here: pass navigator_config_for(scenario) for that),
/// calling `observer` after each tick; the scenario's `faults:` act between the simulator and the navigator.
/// Ends when the navigator finishes, the robot collides, the scenario's timeout passes or `stop_requested`
/// says so. The navigator's stop at the goal is a success only within mission.goal_tolerance_m of the true
/// goal; farther it is a failure (a false success). Throws ConfigError/InputError for a bad configuration or
/// scenario. A scenario with a route is repeated as one (its key views from scenario_route).
MissionOutcome run_mission(const sim::Scenario& scenario, std::uint64_t seed, const navigation::NavigatorConfig& config,
                           const MissionObserver& observer = {}, const StopRequest& stop_requested = {});

}  // namespace vsnav::experiments
