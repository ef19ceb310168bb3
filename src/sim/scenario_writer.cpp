// The inverse of scenario.cpp's reader: a Scenario as the YAML file format of docs/sim.md, read back to the last
// bit (a saved random scenario must rerun its batch run exactly).

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>

#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "fault_fields.hpp"
#include "vsnav/sim/scenario.hpp"

namespace vsnav::sim {

namespace {

using geometry::deg_to_rad;
using geometry::rad_to_deg;

// The shortest decimal that reads back as exactly `value` (std::to_chars without a precision).
std::string shortest_decimal(double value) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof(text), value).ptr;
  return std::string(text, end);
}

// A number as the shortest exact decimal. yaml-cpp writes a fixed count of significant digits: 15 lose the
// last bits (1e-15 in a wall corner, and a batch run no longer reproduces from its file), 17 turn 0.4 into
// 0.40000000000000002.
struct Decimal {
  double value;
};

YAML::Emitter& operator<<(YAML::Emitter& out, Decimal number) {
  if (!std::isfinite(number.value)) {
    return out << number.value;  // .inf and .nan, as YAML spells them
  }
  return out << shortest_decimal(number.value);
}

// An angle [rad] as the degrees a `_deg` key holds (file_degrees).
struct Degrees {
  double radians;
};

YAML::Emitter& operator<<(YAML::Emitter& out, Degrees angle) { return out << Decimal{file_degrees(angle.radians)}; }

void point(YAML::Emitter& out, std::initializer_list<double> values) {
  out << YAML::Flow << YAML::BeginSeq;
  for (const double value : values) {
    out << Decimal{value};
  }
  out << YAML::EndSeq;
}

void pose(YAML::Emitter& out, const geometry::Pose2& value) {
  out << YAML::Flow << YAML::BeginMap << YAML::Key << "x" << YAML::Value << Decimal{value.x} << YAML::Key << "y"
      << YAML::Value << Decimal{value.y} << YAML::Key << "heading_deg" << YAML::Value << Degrees{value.theta}
      << YAML::EndMap;
}

void mount(YAML::Emitter& out, const SensorMount& value) {
  out << YAML::Key << "mount" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "x" << YAML::Value
      << Decimal{value.x} << YAML::Key << "y" << YAML::Value << Decimal{value.y} << YAML::Key << "z" << YAML::Value
      << Decimal{value.z} << YAML::EndMap;
}

}  // namespace

double file_degrees(double radians) {
  // deg_to_rad(rad_to_deg(r)) is r, or an ulp or two off: the degrees that read back as r, when there are some,
  // are among the few doubles next to rad_to_deg(r).
  constexpr int kUlps = 4;
  const double nearest = rad_to_deg(radians);
  if (!std::isfinite(nearest)) {
    return nearest;
  }
  double candidate = nearest;
  for (int k = 0; k < kUlps; ++k) {
    candidate = std::nextafter(candidate, -std::numeric_limits<double>::infinity());
  }
  double best = nearest;
  std::size_t best_length = std::numeric_limits<std::size_t>::max();
  int best_offset = 0;
  for (int offset = -kUlps; offset <= kUlps; ++offset) {
    if (deg_to_rad(candidate) == radians) {
      const std::size_t length = shortest_decimal(candidate).size();
      if (length < best_length || (length == best_length && std::abs(offset) < std::abs(best_offset))) {
        best = candidate;
        best_length = length;
        best_offset = offset;
      }
    }
    candidate = std::nextafter(candidate, std::numeric_limits<double>::infinity());
  }
  return best;
}

double file_angle(double radians) { return deg_to_rad(file_degrees(radians)); }

std::string scenario_to_yaml(const Scenario& scenario) {
  YAML::Emitter out;
  // Numbers written here go through Decimal; the faults section writes plain doubles, exact with max_digits10.
  out.SetDoublePrecision(std::numeric_limits<double>::max_digits10);
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << scenario.name;

  const World& world = scenario.world;
  out << YAML::Key << "world" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "wall_height" << YAML::Value << Decimal{world.wall_height};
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
    out << YAML::Key << "facing_deg" << YAML::Value << Degrees{poster.facing} << YAML::EndMap;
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
      out << YAML::Key << "yaw_deg" << YAML::Value << Degrees{box->yaw} << YAML::Key << "height" << YAML::Value
          << Decimal{box->height} << YAML::EndMap;
    } else {
      const auto& cylinder = std::get<CylinderObstacle>(obstacle);
      out << YAML::Key << "cylinder" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "center"
          << YAML::Value;
      point(out, {cylinder.center.x(), cylinder.center.y()});
      out << YAML::Key << "radius" << YAML::Value << Decimal{cylinder.radius} << YAML::Key << "height" << YAML::Value
          << Decimal{cylinder.height} << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  if (!world.people.empty()) {
    out << YAML::Key << "people" << YAML::Value << YAML::BeginSeq;
    for (const Walker& walker : world.people) {
      out << YAML::BeginMap << YAML::Key << "radius" << YAML::Value << Decimal{walker.radius} << YAML::Key
          << "height" << YAML::Value << Decimal{walker.height} << YAML::Key << "speed" << YAML::Value
          << Decimal{walker.speed} << YAML::Key << "start_s" << YAML::Value << Decimal{walker.start_s};
      out << YAML::Key << "path" << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (const Eigen::Vector2d& p : walker.path) {
        point(out, {p.x(), p.y()});
      }
      out << YAML::EndSeq;
      if (!walker.pause_s.empty()) {
        out << YAML::Key << "pause_s" << YAML::Value << YAML::Flow << YAML::BeginSeq;
        for (const double pause : walker.pause_s) {
          out << Decimal{pause};
        }
        out << YAML::EndSeq;
      }
      out << YAML::Key << "repeat" << YAML::Value << walker.repeat;
      out << YAML::Key << "attentive" << YAML::Value << walker.attentive << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;

  const RobotConfig& robot = scenario.robot;
  out << YAML::Key << "robot" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "start" << YAML::Value;
  pose(out, robot.start);
  out << YAML::Key << "radius" << YAML::Value << Decimal{robot.radius};
  out << YAML::Key << "max_speed" << YAML::Value << Decimal{robot.limits.max_speed};
  out << YAML::Key << "max_turn_rate_deg" << YAML::Value << Degrees{robot.limits.max_turn_rate};
  out << YAML::EndMap;

  const SensorsConfig& sensors = scenario.sensors;
  out << YAML::Key << "sensors" << YAML::Value << YAML::BeginMap;
  const CameraConfig& camera = sensors.camera;
  out << YAML::Key << "camera" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "width" << YAML::Value << camera.width << YAML::Key << "height" << YAML::Value << camera.height
      << YAML::Key << "hfov_deg" << YAML::Value << Degrees{camera.hfov} << YAML::Key << "rate_hz" << YAML::Value
      << Decimal{camera.rate_hz};
  mount(out, camera.mount);
  out << YAML::Key << "noise_sigma" << YAML::Value << Decimal{camera.noise_sigma} << YAML::Key << "shutter_time"
      << YAML::Value << Decimal{camera.shutter_time} << YAML::Key << "exposure" << YAML::Value << Decimal{camera.exposure}
      << YAML::Key << "exposure_jitter" << YAML::Value << Decimal{camera.exposure_jitter} << YAML::EndMap;
  const LaserConfig& laser = sensors.laser;
  out << YAML::Key << "laser" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "fov_deg" << YAML::Value << Degrees{laser.fov} << YAML::Key << "beams" << YAML::Value
      << laser.beams << YAML::Key << "range_min" << YAML::Value << Decimal{laser.range_min} << YAML::Key << "range_max"
      << YAML::Value << Decimal{laser.range_max} << YAML::Key << "rate_hz" << YAML::Value << Decimal{laser.rate_hz};
  mount(out, laser.mount);
  out << YAML::Key << "range_sigma" << YAML::Value << Decimal{laser.range_sigma} << YAML::Key << "outlier_rate"
      << YAML::Value << Decimal{laser.outlier_rate} << YAML::EndMap;
  const OdometryConfig& odometry = sensors.odometry;
  out << YAML::Key << "odometry" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "rate_hz" << YAML::Value << Decimal{odometry.rate_hz} << YAML::Key << "v_sigma" << YAML::Value
      << Decimal{odometry.v_sigma} << YAML::Key << "w_sigma" << YAML::Value << Decimal{odometry.w_sigma} << YAML::Key
      << "wheel_radius_error" << YAML::Value << Decimal{odometry.wheel_radius_error} << YAML::Key << "track_width_error"
      << YAML::Value << Decimal{odometry.track_width_error} << YAML::EndMap;
  if (sensors.stereo) {
    out << YAML::Key << "stereo" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "baseline"
        << YAML::Value << Decimal{sensors.stereo->baseline} << YAML::EndMap;
  }
  out << YAML::EndMap;

  out << YAML::Key << "mission" << YAML::Value << YAML::BeginMap;
  if (scenario.mission.route.empty()) {
    out << YAML::Key << "landmark" << YAML::Value << scenario.mission.landmark;
    out << YAML::Key << "goal" << YAML::Value;
    pose(out, scenario.mission.goal);
  } else {
    out << YAML::Key << "route" << YAML::Value << YAML::BeginSeq;
    for (const RouteKeyView& key : scenario.mission.route) {
      out << YAML::BeginMap << YAML::Key << "landmark" << YAML::Value << key.landmark << YAML::Key << "goal"
          << YAML::Value;
      pose(out, key.goal);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  if (!scenario.mission.route_file.empty()) {
    out << YAML::Key << "route_file" << YAML::Value << scenario.mission.route_file;
  }
  if (!scenario.mission.teach_path.empty()) {
    out << YAML::Key << "teach_path" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const TeachWaypoint& waypoint : scenario.mission.teach_path) {
      if (waypoint.heading) {
        out << YAML::Flow << YAML::BeginSeq << Decimal{waypoint.position.x()} << Decimal{waypoint.position.y()}
            << Degrees{*waypoint.heading} << YAML::EndSeq;
      } else {
        point(out, {waypoint.position.x(), waypoint.position.y()});
      }
    }
    out << YAML::EndSeq;
  }
  out << YAML::Key << "timeout_s" << YAML::Value << Decimal{scenario.mission.timeout_s};
  out << YAML::Key << "goal_tolerance_m" << YAML::Value << Decimal{scenario.mission.goal_tolerance_m};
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
