#include "vsnav/experiments/route_teaching.hpp"

#include <cmath>
#include <sstream>

#include "vsnav/control/waypoint_following.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/parameter_checks.hpp"
#include "vsnav/report/plot.hpp"
#include "vsnav/report/world_plot.hpp"
#include "vsnav/sim/simulation.hpp"

namespace vsnav::experiments {

namespace {

// The world as it is taught: no obstacles, nobody walking about, no faults (a person drives the robot through
// empty rooms).
sim::Scenario teach_world(const sim::Scenario& scenario) {
  sim::Scenario taught = scenario;
  taught.world.obstacles.clear();
  taught.world.people.clear();
  taught.faults = {};
  return taught;
}

std::vector<navigation::TeachLandmark> world_landmarks(const sim::World& world) {
  std::vector<navigation::TeachLandmark> landmarks;
  for (const sim::Poster& poster : world.posters) {
    landmarks.push_back({poster.id, sim::poster_texture(poster), Eigen::Vector2d(poster.width, poster.height)});
  }
  return landmarks;
}

control::WaypointFollowingParams follower_params(const sim::Scenario& scenario) {
  control::WaypointFollowingParams params;
  params.speed = std::min(params.speed, scenario.robot.limits.max_speed);
  params.max_turn_rate = std::min(params.max_turn_rate, scenario.robot.limits.max_turn_rate);
  return params;
}

std::string point_text(const Eigen::Vector2d& point) {
  std::ostringstream text;
  text.precision(3);
  text << "(" << point.x() << ", " << point.y() << ")";
  return text.str();
}

}  // namespace

TeachRun teach_route(const sim::Scenario& scenario, std::uint64_t seed, const navigation::NavigatorConfig& config,
                     const TeachProgress& progress) {
  const sim::MissionConfig& mission = scenario.mission;
  if (mission.teach_path.empty()) {
    throw ConfigError("mission.teach_path",
                      "the scenario has no teach path: give the waypoints the teach drive "
                      "goes through from robot.start, [x, y] or [x, y, heading_deg]");
  }
  std::vector<control::Waypoint> path{{scenario.robot.start.translation(), std::nullopt}};
  for (const sim::TeachWaypoint& waypoint : mission.teach_path) {
    path.push_back({waypoint.position, waypoint.heading});
  }
  control::WaypointFollower follower(path, follower_params(scenario));
  sim::Simulation simulation(teach_world(scenario), seed);
  navigation::RouteTeacher teacher(world_landmarks(scenario.world), scenario.sensors.camera.pinhole(), config.teach,
                                   config.tracker);
  const double period = 1.0 / scenario.sensors.camera.rate_hz;

  TeachRun run;
  geometry::Pose2 odom_T_robot;
  geometry::UnicycleVelocity command;
  double dt = 0.0;
  bool resting = false;  // the path's end reached: one more image at rest is the last
  while (true) {
    const sim::SimulatedReadings readings = simulation.step(command, dt);
    dt = period;
    const sim::GroundTruth truth = simulation.ground_truth();
    if (truth.collided) {
      throw InputError("the teach drive touched a wall at t = " + format_number(truth.stamp) + " s, at " +
                       point_text(truth.world_T_robot.translation()) +
                       ": move mission.teach_path's waypoints clear of the walls by more than the robot's radius");
    }
    if (readings.odometry) {
      odom_T_robot = readings.odometry->odom_T_robot;
    }
    if (readings.image) {
      teacher.add_image(*readings.image, odom_T_robot);
      run.trajectory.push_back(truth.world_T_robot);
      ++run.images;
      if (progress) {
        progress(simulation.time(), teacher.taught().size());
      }
      if (resting) {
        break;
      }
    }
    command = follower.command(truth.world_T_robot);
    resting = follower.finished();
    if (simulation.time() >= mission.timeout_s) {
      throw InputError("the teach drive did not reach the end of mission.teach_path within mission.timeout_s = " +
                       format_number(mission.timeout_s) + " s (it was at " +
                       point_text(truth.world_T_robot.translation()) + ")");
    }
  }
  run.route = teacher.finish();
  run.taught = teacher.taught();
  for (const navigation::TaughtKeyView& key : run.taught) {
    run.world_T_keys.push_back(run.trajectory[static_cast<std::size_t>(key.image_index)]);
  }
  run.duration_s = simulation.time();
  return run;
}

sim::Scenario repeat_scenario(const sim::Scenario& scenario, const TeachRun& run, const std::string& route_file,
                              const std::filesystem::path& from_folder, const std::filesystem::path& to_folder) {
  sim::Scenario repeat = scenario;
  repeat.name = scenario.name + "_repeat";
  repeat.mission.teach_path.clear();
  repeat.mission.route.clear();
  for (std::size_t i = 0; i < run.route.key_views.size(); ++i) {
    repeat.mission.route.push_back({run.route.key_views[i].landmark, run.world_T_keys[i]});
  }
  repeat.mission.landmark = repeat.mission.route.back().landmark;
  repeat.mission.goal = repeat.mission.route.back().goal;
  repeat.mission.route_file = route_file;
  repeat.mission.route_folder = to_folder / route_file;
  for (sim::Poster& poster : repeat.world.posters) {
    if (poster.image.rfind("procedural:", 0) != 0) {
      poster.image = std::filesystem::relative(std::filesystem::absolute(from_folder / poster.image),
                                               std::filesystem::absolute(to_folder))
                         .string();
    }
  }
  return repeat;
}

void save_teach_map(const sim::Scenario& scenario, const TeachRun& run, const std::filesystem::path& path) {
  sim::Scenario taught = teach_world(scenario);
  taught.mission.route.clear();
  for (std::size_t i = 0; i < run.route.key_views.size(); ++i) {
    taught.mission.route.push_back({run.route.key_views[i].landmark, run.world_T_keys[i]});
  }
  taught.mission.landmark = taught.mission.route.back().landmark;
  taught.mission.goal = taught.mission.route.back().goal;
  report::Figure figure(1, 1, 900, 800);
  report::Axes& axes = figure.axes();
  std::vector<Eigen::Vector2d> drive;
  for (const geometry::Pose2& pose : run.trajectory) {
    drive.push_back(pose.translation());
  }
  axes.line(drive, {report::colors::grey, 1.5, report::Dash::solid, "teach drive"});
  std::vector<Eigen::Vector2d> by_odometry;
  for (const geometry::Pose2& pose : navigation::key_view_poses(run.route)) {
    by_odometry.push_back((scenario.robot.start * pose).translation());
  }
  axes.scatter(by_odometry, {report::kRouteColor, 4.0, report::Marker::cross, "key views by odometry"});
  for (std::size_t i = 0; i < run.taught.size(); ++i) {
    axes.text(run.world_T_keys[i].translation() + Eigen::Vector2d(0.0, -1.8 * scenario.robot.radius),
              run.route.key_views[i].landmark + " (" + navigation::to_string(run.taught[i].cause) + ")",
              report::kRouteColor, 9.0);
  }
  report::draw_world(axes, taught);
  axes.title(scenario.name + ": " + std::to_string(run.route.key_views.size()) + " key views taught in " +
             format_number(std::round(run.duration_s * 10.0) / 10.0) + " s of driving");
  figure.save(path);
}

void save_odometry_teach_map(const navigation::Route& route, const std::vector<navigation::TaughtKeyView>& taught,
                             const std::vector<geometry::Pose2>& drive, const std::string& title,
                             const std::filesystem::path& path) {
  if (taught.size() != route.key_views.size()) {
    throw InputError("a teach map needs one taught record per key view (got " + std::to_string(taught.size()) +
                     " for " + std::to_string(route.key_views.size()) + ")");
  }
  constexpr double kArrowLength = 0.4;  // [m] a key view's heading
  report::Figure figure(1, 1, 900, 800);
  report::Axes& axes = figure.axes();
  std::vector<Eigen::Vector2d> driven;
  for (const geometry::Pose2& pose : drive) {
    driven.push_back(pose.translation());
  }
  axes.line(driven, {report::colors::grey, 1.5, report::Dash::solid, "drive (odometry)"});
  if (!driven.empty()) {
    axes.scatter(std::vector<Eigen::Vector2d>{driven.front()},
                 {report::colors::grey, 5.0, report::Marker::square, "start"});
  }
  std::vector<Eigen::Vector2d> keys;
  for (std::size_t i = 0; i < taught.size(); ++i) {
    const geometry::Pose2& key = taught[i].odom_T_robot;
    keys.push_back(key.translation());
    const Eigen::Vector2d heading(std::cos(key.theta), std::sin(key.theta));
    axes.arrow(key.translation(), key.translation() + kArrowLength * heading,
               {report::kRouteColor, 2.0, report::Dash::solid, ""});
    axes.text(
        key.translation() - 0.5 * kArrowLength * heading + Eigen::Vector2d(0.0, -0.25),
        std::to_string(i + 1) + " " + route.key_views[i].landmark + " (" + navigation::to_string(taught[i].cause) + ")",
        report::kRouteColor, 9.0);
  }
  axes.scatter(keys, {report::kRouteColor, 4.0, report::Marker::circle, "key views"});
  axes.equal_aspect().grid().legend().xlabel("x [m], odometry frame").ylabel("y [m]");
  axes.title(title);
  figure.save(path);
}

}  // namespace vsnav::experiments
