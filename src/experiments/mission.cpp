#include "vsnav/experiments/mission.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/se3.hpp"
#include "vsnav/navigation/navigator.hpp"
#include "vsnav/navigation/route_folder.hpp"
#include "vsnav/sim/ground_truth.hpp"

namespace vsnav::experiments {

namespace {

// [m/s] a robot moving towards what it touched faster than this collided while moving (issue #23).
constexpr double kMovingTowards = 0.05;

navigation::SensorFrame to_frame(const sim::SimulatedReadings& readings, double stamp) {
  navigation::SensorFrame frame;
  frame.stamp = stamp;
  frame.image = readings.image;
  frame.stereo = readings.right_image;
  if (readings.scan) {
    frame.scan = to_laser_scan(*readings.scan);
  }
  if (readings.odometry) {
    const sim::OdometryReading& odometry = *readings.odometry;
    frame.odom = navigation::OdometryReading{odometry.stamp, odometry.odom_T_robot, odometry.velocity.linear,
                                             odometry.velocity.angular};
  }
  return frame;
}

// What the robot touched, when, and for a person whether the robot drove into it or it walked into the robot.
std::string contact_reason(const sim::GroundTruth& truth) {
  const double stamp = truth.contact ? truth.contact->stamp : truth.stamp;
  if (!truth.contact || !truth.contact->person) {
    return "the robot touched a wall or an obstacle at t = " + std::to_string(stamp) + " s";
  }
  const std::string person = "a person (world.people[" + std::to_string(*truth.contact->person) + "])";
  if (truth.contact->approach_speed > kMovingTowards) {
    return "the robot touched " + person + " at t = " + std::to_string(stamp) + " s, driving towards it at " +
           std::to_string(truth.contact->approach_speed) + " m/s";
  }
  return person + " walked into the robot at t = " + std::to_string(stamp) + " s, the robot standing or moving away";
}

}  // namespace

laser::LaserScan to_laser_scan(const sim::SimulatedScan& simulated) {
  laser::LaserScan scan;
  scan.stamp = simulated.stamp;
  scan.angle_min = simulated.angle_min;
  scan.angle_increment = simulated.angle_increment;
  scan.range_min = simulated.range_min;
  scan.range_max = simulated.range_max;
  scan.ranges.assign(simulated.ranges.begin(), simulated.ranges.end());
  return scan;
}

std::string_view to_string(MissionResult result) {
  switch (result) {
    case MissionResult::success:
      return "success";
    case MissionResult::collided:
      return "collided";
    case MissionResult::timed_out:
      return "timed-out";
    case MissionResult::failed:
      return "failed";
    case MissionResult::interrupted:
      return "interrupted";
  }
  return "unknown";
}

namespace {

// The noise-free view from `goal` as a reference, and the true corners of the poster `landmark` in it; `key` is
// the scenario's key path of the two, for errors.
struct ReferenceView {
  cv::Mat image;
  vision::Quad corners{};
  const sim::Poster* poster = nullptr;
};

ReferenceView reference_view(const sim::Simulation& simulation, const std::string& landmark,
                             const geometry::Pose2& goal, const std::string& key) {
  const sim::Scenario& scenario = simulation.scenario();
  ReferenceView view;
  view.poster = scenario.world.find_poster(landmark);
  if (view.poster == nullptr) {
    throw ConfigError(key + ".landmark", "no poster has the id '" + landmark + "'");
  }
  const sim::CameraConfig& camera = scenario.sensors.camera;
  const geometry::PinholeCamera pinhole = camera.pinhole();
  view.image = simulation.render_view(goal);
  const auto corners = sim::poster_corners_in_image(*view.poster, sim::camera_pose_on_robot(goal, camera.mount), pinhole);
  for (std::size_t i = 0; i < 4; ++i) {
    if (!corners[i] || !pinhole.in_image(*corners[i])) {
      throw ConfigError(key + ".goal", "the landmark '" + landmark + "' is not wholly in view from there");
    }
    view.corners[i] = *corners[i];
  }
  return view;
}

}  // namespace

navigation::MissionTarget mission_target(const sim::Simulation& simulation) {
  const sim::Scenario& scenario = simulation.scenario();
  const ReferenceView view = reference_view(simulation, scenario.mission.landmark, scenario.mission.goal, "mission");
  const sim::CameraConfig& camera = scenario.sensors.camera;
  navigation::MissionTarget target;
  target.camera = camera.pinhole();
  target.reference_image = view.image;
  target.reference_corners = view.corners;
  target.robot_T_cam = geometry::robot_T_cam(camera.mount.x, camera.mount.y, camera.mount.z);
  target.robot_T_laser = scenario.sensors.laser.mount.robot_T_sensor();
  target.poster_size = Eigen::Vector2d(view.poster->width, view.poster->height);
  if (scenario.sensors.stereo) {
    target.stereo_baseline = scenario.sensors.stereo->baseline;
  }
  return target;
}

navigation::Route mission_route(const sim::Simulation& simulation) {
  const sim::Scenario& scenario = simulation.scenario();
  navigation::Route route;
  geometry::Pose2 world_T_previous = scenario.robot.start;
  for (std::size_t i = 0; i < scenario.mission.route.size(); ++i) {
    const sim::RouteKeyView& key = scenario.mission.route[i];
    const ReferenceView view =
        reference_view(simulation, key.landmark, key.goal, "mission.route[" + std::to_string(i) + "]");
    navigation::KeyView key_view;
    key_view.landmark = key.landmark;
    key_view.reference_image = view.image;
    key_view.reference_corners = view.corners;
    key_view.landmark_size = Eigen::Vector2d(view.poster->width, view.poster->height);
    key_view.previous_T_key = geometry::between(world_T_previous, key.goal);
    route.key_views.push_back(std::move(key_view));
    world_T_previous = key.goal;
  }
  return route;
}

navigation::Route scenario_route(const sim::Simulation& simulation) {
  const sim::MissionConfig& mission = simulation.scenario().mission;
  if (mission.route_file.empty()) {
    return mission_route(simulation);
  }
  navigation::Route route = navigation::load_route(mission.route_folder);
  if (!mission.route.empty() && mission.route.size() != route.key_views.size()) {
    throw ConfigError("mission.route", "gives " + std::to_string(mission.route.size()) +
                                           " true key views, but the taught route in '" +
                                           mission.route_folder.string() + "' has " +
                                           std::to_string(route.key_views.size()));
  }
  return route;
}

bool is_route(const sim::Scenario& scenario) {
  return !scenario.mission.route.empty() || !scenario.mission.route_file.empty();
}

navigation::NavigatorConfig navigator_config_for(const sim::Scenario& scenario, const navigation::NavigatorConfig& base) {
  navigation::NavigatorConfig config = navigation::parse_navigator_config(scenario.navigator_yaml, base);
  config.robot.radius = scenario.robot.radius;
  config.robot.limits.max_linear_speed = scenario.robot.limits.max_speed;
  config.robot.limits.max_angular_speed = scenario.robot.limits.max_turn_rate;
  navigation::validate(config);
  return config;
}

MissionOutcome run_mission(const sim::Scenario& scenario, std::uint64_t seed, const navigation::NavigatorConfig& config,
                           const MissionObserver& observer, const StopRequest& stop_requested) {
  const auto start = std::chrono::steady_clock::now();
  sim::Simulation simulation(scenario, seed);
  const std::unique_ptr<navigation::Navigator> navigator =
      is_route(scenario)
          ? std::make_unique<navigation::Navigator>(config, mission_target(simulation), scenario_route(simulation))
          : std::make_unique<navigation::Navigator>(config, mission_target(simulation));
  const double period = 1.0 / scenario.sensors.camera.rate_hz;  // one tick per camera frame

  MissionOutcome outcome;
  geometry::UnicycleVelocity command;
  double dt = 0.0;  // the first tick reads what every sensor gives at t = 0
  while (true) {
    const sim::SimulatedReadings readings = simulation.step(command, dt);
    dt = period;
    const navigation::SensorFrame frame = to_frame(readings, simulation.time());
    const navigation::TickReport report = navigator->step(frame);
    ++outcome.ticks;
    outcome.stereo_fallbacks += report.stereo_fallback ? 1 : 0;
    const sim::GroundTruth truth = simulation.ground_truth();
    if (observer) {
      observer(report, truth, frame);
    }
    command = report.command;
    if (truth.collided) {
      outcome.result = MissionResult::collided;
      outcome.reason = contact_reason(truth);
      break;
    }
    if (navigator->finished()) {
      const bool reached = navigator->state() == navigation::MissionState::reached;
      outcome.result = reached ? MissionResult::success : MissionResult::failed;
      outcome.reason = reached ? "the navigator stopped at the goal" : navigator->failure_reason();
      break;
    }
    if (simulation.time() >= scenario.mission.timeout_s) {
      outcome.result = MissionResult::timed_out;
      std::ostringstream reason;
      reason << "the mission took longer than mission.timeout_s = " << scenario.mission.timeout_s << " s";
      if (report.laser_stale && report.behavior == navigation::Behavior::safe_stop) {
        reason << "; at the end the robot was held in safe-stop (" << navigation::laser_stop_reason(report) << ")";
      }
      outcome.reason = reason.str();
      break;
    }
    // After the tick, so that even a mission stopped at once has one tick to show.
    if (stop_requested && stop_requested()) {
      outcome.result = MissionResult::interrupted;
      outcome.reason = "stopped from outside at t = " + std::to_string(simulation.time()) + " s, before the mission ended";
      break;
    }
  }
  const sim::GroundTruth truth = simulation.ground_truth();
  const geometry::Pose2& goal = scenario.mission.goal;
  outcome.final_position_error_m = (truth.world_T_robot.translation() - goal.translation()).norm();
  outcome.final_heading_error_deg =
      std::abs(geometry::rad_to_deg(geometry::angle_difference(truth.world_T_robot.theta, goal.theta)));
  if (outcome.result == MissionResult::success && outcome.final_position_error_m > scenario.mission.goal_tolerance_m) {
    // The navigator believes it is there (its estimate went wrong: a slipped odometry, a false match); the
    // simulator knows it is not.
    outcome.result = MissionResult::failed;
    outcome.reason = "false success: the navigator stopped at the goal as it saw it, but the robot is " +
                     std::to_string(outcome.final_position_error_m) + " m from it (mission.goal_tolerance_m = " +
                     std::to_string(scenario.mission.goal_tolerance_m) + " m)";
  }
  outcome.duration_s = simulation.time();
  outcome.stops_for_recognition = navigator->behavior_machine().stops_for_recognition();
  outcome.reacquisitions = navigator->behavior_machine().reacquisitions();
  outcome.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

}  // namespace vsnav::experiments
