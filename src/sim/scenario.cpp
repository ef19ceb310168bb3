#include "vsnav/sim/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <set>
#include <sstream>

#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/polyline.hpp"
#include "vsnav/sim/procedural_texture.hpp"
#include "vsnav/sim/ray_intersection.hpp"
#include "fault_fields.hpp"
#include "yaml_fields.hpp"

namespace vsnav::sim {

namespace {

using detail::degrees_or;
using detail::Field;
using detail::number_or;
using detail::Range;

constexpr double kInf = std::numeric_limits<double>::infinity();
// How far a poster may sit from its wall, and how far its facing may be from the wall's normal.
constexpr double kPosterWallTolerance = 0.02;  // [m]
const double kPosterFacingTolerance = geometry::deg_to_rad(2.0);

const Range kPositive{0.0, kInf, true, true, "m"};
const Range kCoordinate{-1e4, 1e4, false, false, "m"};
const Range kAnyAngle{-360.0, 360.0, false, false, "deg"};

std::string format(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string point_text(const Eigen::Vector2d& p) {
  std::ostringstream out;
  out << "(" << p.x() << ", " << p.y() << ")";
  return out.str();
}

geometry::Pose2 read_pose(const Field& field) {
  field.expect_map({"x", "y", "heading_deg"});
  return {field.get("x").number(kCoordinate), field.get("y").number(kCoordinate),
          geometry::wrap_angle(degrees_or(field, "heading_deg", 0.0, kAnyAngle))};
}

SensorMount read_mount(const Field& field, const SensorMount& fallback) {
  field.expect_map({"x", "y", "z"});
  return {number_or(field, "x", fallback.x, {-5.0, 5.0, false, false, "m"}),
          number_or(field, "y", fallback.y, {-5.0, 5.0, false, false, "m"}),
          number_or(field, "z", fallback.z, {0.0, 10.0, true, false, "m"})};
}

// The SEED of a `procedural:SEED` image spec, nothing for any other spec (an image file); ConfigError at
// `key_path` for a procedural spec whose SEED is not a whole number ≥ 0.
std::optional<std::uint64_t> procedural_seed(const std::string& image, const std::string& key_path) {
  constexpr std::string_view kProcedural = "procedural:";
  if (image.rfind(kProcedural, 0) != 0) {
    return std::nullopt;
  }
  const std::string seed_text = image.substr(kProcedural.size());
  std::uint64_t seed = 0;
  std::size_t used = 0;
  try {
    seed = std::stoull(seed_text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (seed_text.empty() || used != seed_text.size()) {
    throw ConfigError(key_path, "expected procedural:SEED with a whole number SEED ≥ 0, got '" + image + "'");
  }
  return seed;
}

// The procedural texture of a poster of `width` × `height` [m]: about 1 px per mm, at most 1024 px on a side.
cv::Mat procedural_texture(std::uint64_t seed, double width, double height) {
  const double pixels_per_metre = std::min(1000.0, 1024.0 / std::max(width, height));
  return make_procedural_poster(seed, std::max(16, static_cast<int>(std::lround(width * pixels_per_metre))),
                                std::max(16, static_cast<int>(std::lround(height * pixels_per_metre))));
}

Poster read_poster(const Field& field, const std::filesystem::path& base_directory) {
  field.expect_map({"id", "image", "size", "center", "facing_deg"});
  Poster poster;
  poster.id = field.get("id").text();
  if (const auto size = field.find("size")) {
    const Eigen::Vector2d extent = size->vector2();
    if (!(extent.x() > 0.0 && extent.y() > 0.0)) {
      throw ConfigError(size->path(), "width and height must be > 0 m, got [" + format(extent.x()) + ", " +
                                          format(extent.y()) + "]");
    }
    poster.width = extent.x();
    poster.height = extent.y();
  }
  poster.center = field.get("center").vector3();
  poster.facing = geometry::wrap_angle(geometry::deg_to_rad(field.get("facing_deg").number(kAnyAngle)));
  const auto image = field.find("image");
  poster.image = image ? image->text() : "procedural:0";
  const std::string image_path = image ? image->path() : field.path() + ".image";
  // A procedural texture is generated where the scene is shaded (poster_texture); its spec is checked here. An
  // image file is read now, so that a missing one is an error of the scenario.
  if (!procedural_seed(poster.image, image_path)) {
    poster.texture = load_poster_texture(poster.image, poster.width, poster.height, base_directory, image_path);
  }
  return poster;
}

Obstacle read_obstacle(const Field& field) {
  field.expect_map({"box", "cylinder"});
  if (field.node().size() != 1) {
    throw ConfigError(field.path(), "expected exactly one of box or cylinder");
  }
  if (const auto box_field = field.find("box")) {
    box_field->expect_map({"center", "size", "yaw_deg", "height"});
    BoxObstacle box;
    box.center = box_field->get("center").vector2();
    const Field size = box_field->get("size");
    const Eigen::Vector2d extent = size.vector2();
    if (!(extent.x() > 0.0 && extent.y() > 0.0)) {
      throw ConfigError(size.path(), "both sides must be > 0 m, got [" + format(extent.x()) + ", " +
                                         format(extent.y()) + "]");
    }
    box.size = extent;
    box.yaw = geometry::wrap_angle(degrees_or(*box_field, "yaw_deg", 0.0, kAnyAngle));
    box.height = box_field->get("height").number(kPositive);
    return box;
  }
  const Field cylinder_field = field.get("cylinder");
  cylinder_field.expect_map({"center", "radius", "height"});
  CylinderObstacle cylinder;
  cylinder.center = cylinder_field.get("center").vector2();
  cylinder.radius = cylinder_field.get("radius").number(kPositive);
  cylinder.height = cylinder_field.get("height").number(kPositive);
  return cylinder;
}

Walker read_walker(const Field& field) {
  field.expect_map({"radius", "height", "speed", "start_s", "path", "pause_s", "repeat", "attentive"});
  Walker walker;
  walker.radius = number_or(field, "radius", walker.radius, {0.0, 0.5, true, false, "m"});
  walker.height = number_or(field, "height", walker.height, {0.0, 10.0, true, false, "m"});
  walker.speed = number_or(field, "speed", walker.speed, {0.0, 3.0, true, false, "m/s"});
  walker.start_s = number_or(field, "start_s", walker.start_s, {0.0, 1e6, false, false, "s"});
  for (const Field& point : field.get("path").items(1)) {
    walker.path.push_back(point.vector2());
  }
  if (const auto pauses = field.find("pause_s")) {
    const std::vector<Field> items = pauses->items();
    if (items.size() != walker.path.size()) {
      throw ConfigError(pauses->path(), "expected one pause per waypoint (" + std::to_string(walker.path.size()) +
                                            "), got " + std::to_string(items.size()));
    }
    for (const Field& pause : items) {
      walker.pause_s.push_back(pause.number({0.0, 1e6, false, false, "s"}));
    }
  }
  if (const auto repeat = field.find("repeat")) {
    walker.repeat = repeat->boolean();
  }
  if (const auto attentive = field.find("attentive")) {
    walker.attentive = attentive->boolean();
  }
  return walker;
}

World read_world(const Field& field, const std::filesystem::path& base_directory) {
  field.expect_map({"wall_height", "walls", "posters", "obstacles", "people", "texture_seed"});
  World world;
  world.wall_height = number_or(field, "wall_height", world.wall_height, {0.0, 20.0, true, false, "m"});
  world.texture_seed = static_cast<std::uint64_t>(
      field.find("texture_seed") ? field.get("texture_seed").integer(0, std::numeric_limits<int>::max()) : 1);
  for (const Field& polyline : field.get("walls").items(1)) {
    std::vector<Eigen::Vector2d> points;
    for (const Field& point : polyline.items(2)) {
      points.push_back(point.vector2());
    }
    world.walls.push_back(std::move(points));
  }
  if (const auto posters = field.find("posters")) {
    for (const Field& poster : posters->items()) {
      world.posters.push_back(read_poster(poster, base_directory));
    }
  }
  if (const auto obstacles = field.find("obstacles")) {
    for (const Field& obstacle : obstacles->items()) {
      world.obstacles.emplace_back(read_obstacle(obstacle));
    }
  }
  if (const auto people = field.find("people")) {
    for (const Field& person : people->items()) {
      world.people.push_back(read_walker(person));
    }
  }
  return world;
}

RobotConfig read_robot(const std::optional<Field>& field) {
  RobotConfig robot;
  if (!field) {
    return robot;
  }
  field->expect_map({"start", "radius", "max_speed", "max_turn_rate_deg"});
  if (const auto start = field->find("start")) {
    robot.start = read_pose(*start);
  }
  robot.radius = number_or(*field, "radius", robot.radius, {0.0, 5.0, true, false, "m"});
  robot.limits.max_speed = number_or(*field, "max_speed", robot.limits.max_speed, {0.0, 10.0, true, false, "m/s"});
  robot.limits.max_turn_rate =
      degrees_or(*field, "max_turn_rate_deg", robot.limits.max_turn_rate, {0.0, 720.0, true, false, "deg/s"});
  return robot;
}

CameraConfig read_camera(const Field& field) {
  field.expect_map({"width", "height", "hfov_deg", "rate_hz", "mount", "noise_sigma", "shutter_time", "exposure",
                    "exposure_jitter"});
  CameraConfig camera;
  if (const auto width = field.find("width")) {
    camera.width = width->integer(16, 8192);
  }
  if (const auto height = field.find("height")) {
    camera.height = height->integer(16, 8192);
  }
  camera.hfov = degrees_or(field, "hfov_deg", camera.hfov, {0.0, 170.0, true, true, "deg"});
  camera.rate_hz = number_or(field, "rate_hz", camera.rate_hz, {0.0, 1000.0, true, false, "Hz"});
  if (const auto mount = field.find("mount")) {
    camera.mount = read_mount(*mount, camera.mount);
  }
  camera.noise_sigma = number_or(field, "noise_sigma", camera.noise_sigma, {0.0, 100.0, false, false, "grey levels"});
  camera.shutter_time = number_or(field, "shutter_time", camera.shutter_time, {0.0, 1.0, false, false, "s"});
  camera.exposure = number_or(field, "exposure", camera.exposure, {0.0, 4.0, true, false, ""});
  camera.exposure_jitter = number_or(field, "exposure_jitter", camera.exposure_jitter, {0.0, 0.5, false, false, ""});
  return camera;
}

LaserConfig read_laser(const Field& field) {
  field.expect_map({"fov_deg", "beams", "range_min", "range_max", "rate_hz", "mount", "range_sigma", "outlier_rate"});
  LaserConfig laser;
  laser.fov = degrees_or(field, "fov_deg", laser.fov, {0.0, 360.0, true, false, "deg"});
  if (const auto beams = field.find("beams")) {
    laser.beams = beams->integer(2, 100000);
  }
  laser.range_min = number_or(field, "range_min", laser.range_min, {0.0, 100.0, false, false, "m"});
  laser.range_max = number_or(field, "range_max", laser.range_max, {0.0, 1000.0, true, false, "m"});
  if (laser.range_max <= laser.range_min) {
    throw ConfigError(field.path() + ".range_max", "must be > range_min (" + format(laser.range_min) + " m)");
  }
  laser.rate_hz = number_or(field, "rate_hz", laser.rate_hz, {0.0, 1000.0, true, false, "Hz"});
  if (const auto mount = field.find("mount")) {
    laser.mount = read_mount(*mount, laser.mount);
  }
  laser.range_sigma = number_or(field, "range_sigma", laser.range_sigma, {0.0, 1.0, false, false, "m"});
  laser.outlier_rate = number_or(field, "outlier_rate", laser.outlier_rate, {0.0, 1.0, false, false, ""});
  return laser;
}

OdometryConfig read_odometry(const Field& field) {
  field.expect_map({"rate_hz", "v_sigma", "w_sigma", "wheel_radius_error", "track_width_error"});
  OdometryConfig odometry;
  odometry.rate_hz = number_or(field, "rate_hz", odometry.rate_hz, {0.0, 10000.0, true, false, "Hz"});
  odometry.v_sigma = number_or(field, "v_sigma", odometry.v_sigma, {0.0, 10.0, false, false, "m/s"});
  odometry.w_sigma = number_or(field, "w_sigma", odometry.w_sigma, {0.0, 10.0, false, false, "rad/s"});
  odometry.wheel_radius_error =
      number_or(field, "wheel_radius_error", odometry.wheel_radius_error, {-0.5, 0.5, true, true, ""});
  odometry.track_width_error =
      number_or(field, "track_width_error", odometry.track_width_error, {-0.5, 0.5, true, true, ""});
  return odometry;
}

SensorsConfig read_sensors(const std::optional<Field>& field) {
  SensorsConfig sensors;
  if (!field) {
    return sensors;
  }
  field->expect_map({"camera", "laser", "odometry", "stereo"});
  if (const auto camera = field->find("camera")) {
    sensors.camera = read_camera(*camera);
  }
  if (const auto laser = field->find("laser")) {
    sensors.laser = read_laser(*laser);
  }
  if (const auto odometry = field->find("odometry")) {
    sensors.odometry = read_odometry(*odometry);
  }
  if (const YAML::Node stereo = field->node()["stereo"]; stereo.IsDefined()) {
    const Field stereo_field(stereo, field->path() + ".stereo");
    StereoConfig config;
    if (!stereo.IsNull()) {
      stereo_field.expect_map({"baseline"});
      config.baseline = number_or(stereo_field, "baseline", config.baseline, {0.0, 2.0, true, false, "m"});
    }
    sensors.stereo = config;
  }
  return sensors;
}

// mission.route: two key views or more, the last one the goal.
std::vector<RouteKeyView> read_route(const Field& field) {
  std::vector<RouteKeyView> route;
  const std::vector<Field> entries = field.items();
  if (entries.size() < 2) {
    throw ConfigError(field.path(), "a route needs two key views or more (for one, give mission.landmark and "
                                    "mission.goal instead)");
  }
  for (const Field& entry : entries) {
    entry.expect_map({"landmark", "goal"});
    route.push_back({entry.get("landmark").text(), read_pose(entry.get("goal"))});
  }
  return route;
}

// mission.teach_path: one waypoint or more (the drive starts at robot.start), each [x, y] or [x, y, heading_deg].
std::vector<TeachWaypoint> read_teach_path(const Field& field) {
  std::vector<TeachWaypoint> path;
  for (const Field& point : field.items(1)) {
    const std::vector<Field> values = point.items();
    if (values.size() != 2 && values.size() != 3) {
      throw ConfigError(point.path(), "a waypoint is [x, y] (driven through) or [x, y, heading_deg] (stopped at "
                                      "and turned to the heading)");
    }
    TeachWaypoint waypoint;
    waypoint.position = {values[0].number(kCoordinate), values[1].number(kCoordinate)};
    if (values.size() == 3) {
      waypoint.heading = geometry::wrap_angle(geometry::deg_to_rad(values[2].number(kAnyAngle)));
    }
    path.push_back(waypoint);
  }
  return path;
}

MissionConfig read_mission(const Field& field, const std::filesystem::path& base_directory) {
  field.expect_map({"landmark", "goal", "route", "route_file", "teach_path", "timeout_s", "goal_tolerance_m"});
  MissionConfig mission;
  if (const auto route_file = field.find("route_file")) {
    mission.route_file = route_file->text();
    if (mission.route_file.empty()) {
      throw ConfigError(route_file->path(), "must name a route folder (with route.yaml)");
    }
    mission.route_folder = base_directory / mission.route_file;
  }
  if (const auto teach_path = field.find("teach_path")) {
    mission.teach_path = read_teach_path(*teach_path);
  }

  if (const auto route = field.find("route")) {
    for (const std::string_view key : {"landmark", "goal"}) {
      if (field.find(key)) {
        throw ConfigError(field.path() + "." + std::string(key),
                          "a route's last key view is the goal: give mission.route or mission.landmark and "
                          "mission.goal, not both");
      }
    }
    mission.route = read_route(*route);
    mission.landmark = mission.route.back().landmark;
    mission.goal = mission.route.back().goal;
  } else {
    mission.landmark = field.get("landmark").text();
    mission.goal = read_pose(field.get("goal"));
  }
  mission.timeout_s = number_or(field, "timeout_s", mission.timeout_s, {0.0, 1e6, true, false, "s"});
  mission.goal_tolerance_m =
      number_or(field, "goal_tolerance_m", mission.goal_tolerance_m, {0.0, 100.0, true, false, "m"});
  return mission;
}

// [m] between the floor segments [a, b] and [c, d] (0 when they cross).
double segment_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                        const Eigen::Vector2d& d) {
  if (const auto hit = intersect_ray_segment(a, b - a, c, d); hit && hit->t <= 1.0) {
    return 0.0;
  }
  return std::min({geometry::point_segment_distance(a, c, d), geometry::point_segment_distance(b, c, d),
                   geometry::point_segment_distance(c, a, b), geometry::point_segment_distance(d, a, b)});
}

// Where a body of `radius` walking from `a` to `b` touches the world: an empty text when the way is free.
std::string walk_overlap(const World& world, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double radius) {
  for (std::size_t i = 0; i < world.obstacles.size(); ++i) {
    const double distance = segment_obstacle_distance(a, b, world.obstacles[i]);
    if (distance < radius) {
      return "passes " + format(distance) + " m from world.obstacles[" + std::to_string(i) + "] (< radius " +
             format(radius) + " m)";
    }
  }
  for (const WallSegment& wall : world.wall_segments()) {
    const double distance = segment_distance(a, b, wall.a, wall.b);
    if (distance < radius) {
      return "passes " + format(distance) + " m from the wall from " + point_text(wall.a) + " to " +
             point_text(wall.b) + " (< radius " + format(radius) + " m)";
    }
  }
  return {};
}

// Each person walks clear of the walls and obstacles and does not stand on the robot at the start.
void check_people(const Scenario& scenario) {
  const World& world = scenario.world;
  for (std::size_t i = 0; i < world.people.size(); ++i) {
    const Walker& walker = world.people[i];
    const std::string key = "world.people[" + std::to_string(i) + "].path";
    for (std::size_t k = 0; k < walker.path.size(); ++k) {
      const Eigen::Vector2d& from = walker.path[k];
      const Eigen::Vector2d& to = walker.path[std::min(k + 1, walker.path.size() - 1)];
      if (const std::string problem = walk_overlap(world, from, to, walker.radius); !problem.empty()) {
        throw ConfigError(key + "[" + std::to_string(k) + "]", "the way from " + point_text(from) + " to " +
                                                                   point_text(to) + " " + problem);
      }
    }
    const double apart = (walker.path.front() - scenario.robot.start.translation()).norm();
    if (apart <= walker.radius + scenario.robot.radius) {
      throw ConfigError(key + "[0]", "the person starts on the robot (" + format(apart) + " m from robot.start, <= " +
                                         format(walker.radius + scenario.robot.radius) + " m)");
    }
  }
}

// Where a footprint disc of `radius` at `position` touches the world: an empty text when it is free.
std::string overlap(const World& world, const Eigen::Vector2d& position, double radius) {
  for (std::size_t i = 0; i < world.obstacles.size(); ++i) {
    const double distance = signed_distance_to_obstacle(position, world.obstacles[i]);
    if (distance < radius) {
      const char* kind = std::holds_alternative<BoxObstacle>(world.obstacles[i]) ? "box" : "cylinder";
      return "overlaps world.obstacles[" + std::to_string(i) + "] (a " + kind + ", " +
             (distance < 0.0 ? std::string("its centre is inside it")
                             : "clearance " + format(distance) + " m < radius " + format(radius) + " m") +
             ")";
    }
  }
  for (const WallSegment& wall : world.wall_segments()) {
    const double distance = geometry::point_segment_distance(position, wall.a, wall.b);
    if (distance < radius) {
      return "overlaps the wall from " + point_text(wall.a) + " to " + point_text(wall.b) + " (clearance " +
             format(distance) + " m < radius " + format(radius) + " m)";
    }
  }
  return {};
}

void check_poster_on_wall(const World& world, const Poster& poster, const std::string& key) {
  const Eigen::Vector2d middle = poster.center.head<2>();
  const auto corners = poster.corners();
  double nearest = kInf;
  for (const WallSegment& wall : world.wall_segments()) {
    nearest = std::min(nearest, geometry::point_segment_distance(middle, wall.a, wall.b));
  }
  for (const WallSegment& wall : world.wall_segments()) {
    if (geometry::point_segment_distance(middle, wall.a, wall.b) > kPosterWallTolerance) {
      continue;
    }
    const Eigen::Vector2d along = (wall.b - wall.a).normalized();
    if (std::abs(poster.normal().dot(along)) > std::sin(kPosterFacingTolerance)) {
      throw ConfigError(key + ".facing_deg",
                        "poster '" + poster.id + "' faces " + format(geometry::rad_to_deg(poster.facing)) +
                            " deg, which is not perpendicular to the wall it hangs on (from " + point_text(wall.a) +
                            " to " + point_text(wall.b) + "); use the wall's normal direction");
    }
    for (const int corner : {0, 1}) {
      if (geometry::point_segment_distance(corners[corner].head<2>(), wall.a, wall.b) > kPosterWallTolerance) {
        throw ConfigError(key + ".center", "poster '" + poster.id + "' sticks out past the end of its wall (from " +
                                               point_text(wall.a) + " to " + point_text(wall.b) + ")");
      }
    }
    if (corners[3].z() < 0.0 || corners[0].z() > world.wall_height) {
      throw ConfigError(key + ".center", "poster '" + poster.id + "' spans heights " + format(corners[3].z()) +
                                             " to " + format(corners[0].z()) + " m, outside the wall (0 to " +
                                             format(world.wall_height) + " m)");
    }
    return;
  }
  throw ConfigError(key + ".center", "poster '" + poster.id + "' is not on a wall: its centre " + point_text(middle) +
                                         " is " + format(nearest) + " m from the nearest wall (at most " +
                                         format(kPosterWallTolerance) + " m allowed)");
}

}  // namespace

cv::Mat load_poster_texture(const std::string& image, double width, double height,
                            const std::filesystem::path& base_directory, const std::string& key_path) {
  if (const auto seed = procedural_seed(image, key_path)) {
    return procedural_texture(*seed, width, height);
  }
  const std::filesystem::path file = std::filesystem::path(image).is_absolute() ? std::filesystem::path(image)
                                                                                : base_directory / image;
  cv::Mat texture = cv::imread(file.string(), cv::IMREAD_GRAYSCALE);
  if (texture.empty()) {
    throw ConfigError(key_path, "cannot read the image file '" + file.string() +
                                    "' (give a PNG/JPEG path relative to the scenario file, or procedural:SEED)");
  }
  return texture;
}

cv::Mat poster_texture(const Poster& poster) {
  if (!poster.texture.empty()) {
    return poster.texture;
  }
  const std::string key_path = "poster '" + poster.id + "'.image";
  const auto seed = procedural_seed(poster.image, key_path);
  if (!seed) {
    throw ConfigError(key_path, "has no texture, and '" + poster.image + "' is not procedural:SEED");
  }
  return procedural_texture(*seed, poster.width, poster.height);
}

Scenario parse_scenario(const std::string& yaml_text, const std::filesystem::path& base_directory,
                        const std::string& default_name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError("(file)", "not valid YAML: " + e.msg + " at line " + std::to_string(e.mark.line + 1));
  }
  const Field top(root, "");
  if (!root.IsMap()) {
    throw ConfigError("(file)", "expected a map with the keys name, world, robot, sensors, mission, navigator, faults");
  }
  top.expect_map({"name", "world", "robot", "sensors", "mission", "navigator", "faults"});
  Scenario scenario;
  scenario.name = top.find("name") ? top.get("name").text() : default_name;
  scenario.world = read_world(top.get("world"), base_directory);
  scenario.robot = read_robot(top.find("robot"));
  scenario.sensors = read_sensors(top.find("sensors"));
  scenario.mission = read_mission(top.get("mission"), base_directory);
  if (const std::optional<Field> faults = top.find("faults")) {
    scenario.faults = detail::read_faults(*faults);
  }
  if (const std::optional<Field> navigator = top.find("navigator")) {
    if (!navigator->node().IsMap()) {
      throw ConfigError("navigator", "expected a map of navigator parameters (docs/navigation.md)");
    }
    YAML::Emitter text;
    text << navigator->node();
    scenario.navigator_yaml = std::string(text.c_str()) + "\n";
  }
  validate_scenario(scenario);
  return scenario;
}

Scenario load_scenario(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) {
    throw InputError("cannot open the scenario file '" + file.string() + "'");
  }
  std::stringstream text;
  text << in.rdbuf();
  const std::filesystem::path directory = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  try {
    return parse_scenario(text.str(), directory, file.stem().string());
  } catch (const ConfigError& e) {
    // The message names the file as well as the key path; key_path() stays the bare path.
    throw ConfigError(e.key_path(), e.problem() + " (in " +
                                        file.string() + ")");
  }
}

void validate_scenario(const Scenario& scenario) {
  const World& world = scenario.world;
  if (world.wall_segments().empty()) {
    throw ConfigError("world.walls", "the world needs at least one wall segment of non-zero length");
  }
  std::set<std::string> ids;
  for (std::size_t i = 0; i < world.posters.size(); ++i) {
    const std::string key = "world.posters[" + std::to_string(i) + "]";
    if (!ids.insert(world.posters[i].id).second) {
      throw ConfigError(key + ".id", "poster id '" + world.posters[i].id + "' is used twice");
    }
    check_poster_on_wall(world, world.posters[i], key);
  }
  const double radius = scenario.robot.radius;
  if (const std::string problem = overlap(world, scenario.robot.start.translation(), radius); !problem.empty()) {
    throw ConfigError("robot.start", "the robot at " + point_text(scenario.robot.start.translation()) + " " + problem);
  }
  const auto check_goal = [&](const std::string& landmark, const geometry::Pose2& goal, const std::string& key) {
    if (world.find_poster(landmark) == nullptr) {
      std::string known;
      for (const Poster& poster : world.posters) {
        known += (known.empty() ? "" : ", ") + poster.id;
      }
      throw ConfigError(key + ".landmark", "no poster has the id '" + landmark + "' (posters: " +
                                               (known.empty() ? std::string("none") : known) + ")");
    }
    if (const std::string problem = overlap(world, goal.translation(), radius); !problem.empty()) {
      throw ConfigError(key + ".goal", "the robot at the goal " + point_text(goal.translation()) + " " + problem);
    }
  };
  if (scenario.mission.route.empty()) {
    check_goal(scenario.mission.landmark, scenario.mission.goal, "mission");
  }
  for (std::size_t i = 0; i < scenario.mission.route.size(); ++i) {
    const RouteKeyView& key = scenario.mission.route[i];
    check_goal(key.landmark, key.goal, "mission.route[" + std::to_string(i) + "]");
  }
  for (std::size_t i = 0; i < scenario.faults.person.size(); ++i) {
    const PersonAppears& person = scenario.faults.person[i];
    if (person.distance <= person.radius + radius) {
      throw ConfigError("faults.person[" + std::to_string(i) + "].distance",
                        "must be > radius + robot radius (" + format(person.radius + radius) +
                            " m): the person would appear on the robot");
    }
  }
  check_people(scenario);
  if (scenario.sensors.camera.mount.z >= world.wall_height) {
    throw ConfigError("sensors.camera.mount.z", "the camera must be below the wall height (" +
                                                    format(world.wall_height) + " m)");
  }
  if (scenario.sensors.laser.mount.z >= world.wall_height) {
    throw ConfigError("sensors.laser.mount.z", "the laser must be below the wall height (" +
                                                   format(world.wall_height) + " m)");
  }
}

}  // namespace vsnav::sim
