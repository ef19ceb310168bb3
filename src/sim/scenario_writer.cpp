// The inverse of scenario.cpp's reader: a Scenario as the YAML file format of docs/sim.md.

#include <yaml-cpp/yaml.h>

#include <fstream>

#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "fault_fields.hpp"
#include "vsnav/sim/scenario.hpp"

namespace vsnav::sim {

namespace {

using geometry::rad_to_deg;

void point(YAML::Emitter& out, std::initializer_list<double> values) {
  out << YAML::Flow << YAML::BeginSeq;
  for (const double value : values) {
    out << value;
  }
  out << YAML::EndSeq;
}

void pose(YAML::Emitter& out, const geometry::Pose2& value) {
  out << YAML::Flow << YAML::BeginMap << YAML::Key << "x" << YAML::Value << value.x << YAML::Key << "y"
      << YAML::Value << value.y << YAML::Key << "heading_deg" << YAML::Value << rad_to_deg(value.theta)
      << YAML::EndMap;
}

void mount(YAML::Emitter& out, const SensorMount& value) {
  out << YAML::Key << "mount" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "x" << YAML::Value
      << value.x << YAML::Key << "y" << YAML::Value << value.y << YAML::Key << "z" << YAML::Value << value.z
      << YAML::EndMap;
}

}  // namespace

std::string scenario_to_yaml(const Scenario& scenario) {
  YAML::Emitter out;
  // 15 significant digits: exact to ~1e-15 and short for the values people type (0.4, not 0.40000000000000002).
  out.SetDoublePrecision(15);
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << scenario.name;

  const World& world = scenario.world;
  out << YAML::Key << "world" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "wall_height" << YAML::Value << world.wall_height;
  out << YAML::Key << "texture_seed" << YAML::Value << world.texture_seed;
  out << YAML::Key << "walls" << YAML::Value << YAML::BeginSeq;
  for (const auto& polyline : world.walls) {
    out << YAML::Flow << YAML::BeginSeq;
    for (const Eigen::Vector2d& p : polyline) {
      point(out, {p.x(), p.y()});
    }
    out << YAML::EndSeq;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "posters" << YAML::Value << YAML::BeginSeq;
  for (const Poster& poster : world.posters) {
    out << YAML::BeginMap << YAML::Key << "id" << YAML::Value << poster.id << YAML::Key << "image" << YAML::Value
        << poster.image << YAML::Key << "size" << YAML::Value;
    point(out, {poster.width, poster.height});
    out << YAML::Key << "center" << YAML::Value;
    point(out, {poster.center.x(), poster.center.y(), poster.center.z()});
    out << YAML::Key << "facing_deg" << YAML::Value << rad_to_deg(poster.facing) << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
  for (const Obstacle& obstacle : world.obstacles) {
    out << YAML::BeginMap;
    if (const auto* box = std::get_if<BoxObstacle>(&obstacle)) {
      out << YAML::Key << "box" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "center"
          << YAML::Value;
      point(out, {box->center.x(), box->center.y()});
      out << YAML::Key << "size" << YAML::Value;
      point(out, {box->size.x(), box->size.y()});
      out << YAML::Key << "yaw_deg" << YAML::Value << rad_to_deg(box->yaw) << YAML::Key << "height" << YAML::Value
          << box->height << YAML::EndMap;
    } else {
      const auto& cylinder = std::get<CylinderObstacle>(obstacle);
      out << YAML::Key << "cylinder" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "center"
          << YAML::Value;
      point(out, {cylinder.center.x(), cylinder.center.y()});
      out << YAML::Key << "radius" << YAML::Value << cylinder.radius << YAML::Key << "height" << YAML::Value
          << cylinder.height << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::EndMap;

  const RobotConfig& robot = scenario.robot;
  out << YAML::Key << "robot" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "start" << YAML::Value;
  pose(out, robot.start);
  out << YAML::Key << "radius" << YAML::Value << robot.radius;
  out << YAML::Key << "max_speed" << YAML::Value << robot.limits.max_speed;
  out << YAML::Key << "max_turn_rate_deg" << YAML::Value << rad_to_deg(robot.limits.max_turn_rate);
  out << YAML::EndMap;

  const SensorsConfig& sensors = scenario.sensors;
  out << YAML::Key << "sensors" << YAML::Value << YAML::BeginMap;
  const CameraConfig& camera = sensors.camera;
  out << YAML::Key << "camera" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "width" << YAML::Value << camera.width << YAML::Key << "height" << YAML::Value << camera.height
      << YAML::Key << "hfov_deg" << YAML::Value << rad_to_deg(camera.hfov) << YAML::Key << "rate_hz" << YAML::Value
      << camera.rate_hz;
  mount(out, camera.mount);
  out << YAML::Key << "noise_sigma" << YAML::Value << camera.noise_sigma << YAML::Key << "shutter_time"
      << YAML::Value << camera.shutter_time << YAML::Key << "exposure" << YAML::Value << camera.exposure
      << YAML::Key << "exposure_jitter" << YAML::Value << camera.exposure_jitter << YAML::EndMap;
  const LaserConfig& laser = sensors.laser;
  out << YAML::Key << "laser" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "fov_deg" << YAML::Value << rad_to_deg(laser.fov) << YAML::Key << "beams" << YAML::Value
      << laser.beams << YAML::Key << "range_min" << YAML::Value << laser.range_min << YAML::Key << "range_max"
      << YAML::Value << laser.range_max << YAML::Key << "rate_hz" << YAML::Value << laser.rate_hz;
  mount(out, laser.mount);
  out << YAML::Key << "range_sigma" << YAML::Value << laser.range_sigma << YAML::Key << "outlier_rate"
      << YAML::Value << laser.outlier_rate << YAML::EndMap;
  const OdometryConfig& odometry = sensors.odometry;
  out << YAML::Key << "odometry" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "rate_hz" << YAML::Value << odometry.rate_hz << YAML::Key << "v_sigma" << YAML::Value
      << odometry.v_sigma << YAML::Key << "w_sigma" << YAML::Value << odometry.w_sigma << YAML::Key
      << "wheel_radius_error" << YAML::Value << odometry.wheel_radius_error << YAML::Key << "track_width_error"
      << YAML::Value << odometry.track_width_error << YAML::EndMap;
  if (sensors.stereo) {
    out << YAML::Key << "stereo" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "baseline"
        << YAML::Value << sensors.stereo->baseline << YAML::EndMap;
  }
  out << YAML::EndMap;

  out << YAML::Key << "mission" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "landmark" << YAML::Value << scenario.mission.landmark;
  out << YAML::Key << "goal" << YAML::Value;
  pose(out, scenario.mission.goal);
  out << YAML::Key << "timeout_s" << YAML::Value << scenario.mission.timeout_s;
  out << YAML::Key << "goal_tolerance_m" << YAML::Value << scenario.mission.goal_tolerance_m;
  out << YAML::EndMap;
  if (!scenario.faults.empty()) {
    out << YAML::Key << "faults" << YAML::Value;
    detail::write_faults(out, scenario.faults);
  }
  if (!scenario.navigator_yaml.empty()) {
    out << YAML::Key << "navigator" << YAML::Value << YAML::Load(scenario.navigator_yaml);
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void save_scenario(const Scenario& scenario, const std::filesystem::path& file) {
  std::ofstream stream(file);
  stream << scenario_to_yaml(scenario);
  if (!stream) {
    throw InputError("cannot write the scenario file '" + file.string() + "'");
  }
}

}  // namespace vsnav::sim
