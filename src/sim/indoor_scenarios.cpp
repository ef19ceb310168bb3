#include "vsnav/sim/indoor_scenarios.hpp"

#include <algorithm>
#include <cmath>

#include "draft_shapes.hpp"
#include "random_draws.hpp"
#include "scenario_draft_checks.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/sim/camera_renderer.hpp"
#include "vsnav/sim/ground_truth.hpp"
#include "vsnav/sim/procedural_texture.hpp"
#include "vsnav/sim/people_scenarios.hpp"
#include "vsnav/sim/route_scenarios.hpp"
#include "vsnav/sim/scenario_generator.hpp"

namespace vsnav::sim {

namespace {

using detail::rectangle;
using detail::Rng;
using detail::start_facing;
using detail::uniform;
using detail::uniform_int;
using geometry::deg_to_rad;
using geometry::pi;

// Each draw below is a statement of its own: the order in which a call's arguments are evaluated is the
// compiler's, and a seed must give the same scenario from every compiler.

// The poster on the wall x = `wall_x` at height ~1.2 m, facing −x, and the goal 2–3 m in front of it.
struct Target {
  Poster poster;
  geometry::Pose2 goal;
};

Target target_on_wall(Rng& rng, double wall_x, double poster_y, std::uint64_t seed) {
  Target target;
  target.poster.id = "goal";
  const double scale = uniform(rng, 0.9, 1.3);
  target.poster.width = 0.558 * scale;
  target.poster.height = 0.735 * scale;
  const double poster_z = uniform(rng, 1.0, 1.4);
  target.poster.center = {wall_x, poster_y, poster_z};
  target.poster.facing = pi;
  target.poster.image = "procedural:" + std::to_string(seed);
  const double goal_depth = uniform(rng, 2.0, 3.0);
  const double goal_offset = uniform(rng, -0.2, 0.2);
  const double goal_heading = uniform(rng, -deg_to_rad(8.0), deg_to_rad(8.0));
  target.goal = {wall_x - goal_depth, poster_y + goal_offset, file_angle(goal_heading)};
  return target;
}

// A box of `length` × `depth` against the wall y = ±`half_width` (side +1 or −1), its centre at `x`.
BoxObstacle against_side_wall(double x, double half_width, int side, double length, double depth, double height) {
  BoxObstacle box;
  box.size = {length, depth};
  box.center = {x, side * (half_width - 0.5 * depth - 0.02)};
  box.height = height;
  return box;
}

// `count` boxes against the side walls y = ±`half_width`, their sizes and places drawn in the ranges given (the
// height too unless `height.lo` = `height.hi`): furniture, shelves.
struct SizeRange {
  double lo;
  double hi;
};

void add_wall_furniture(Rng& rng, World& world, int count, double half_width, SizeRange length, SizeRange depth,
                        SizeRange height, SizeRange x) {
  for (int i = 0; i < count; ++i) {
    const double box_length = uniform(rng, length.lo, length.hi);
    const double box_depth = uniform(rng, depth.lo, depth.hi);
    const double box_height = height.lo == height.hi ? height.lo : uniform(rng, height.lo, height.hi);
    const int side = uniform_int(rng, 0, 1) == 0 ? -1 : 1;
    const double box_x = uniform(rng, x.lo, x.hi);
    world.obstacles.emplace_back(against_side_wall(box_x, half_width, side, box_length, box_depth, box_height));
  }
}

Scenario corridor_draft(Rng& rng, const IndoorOptions& options, std::uint64_t seed) {
  Scenario scenario;
  const double length = uniform(rng, 9.0, 14.0);
  const double width = uniform(rng, 1.5, 2.5);
  const double half = 0.5 * width;
  scenario.world.walls.push_back(rectangle(0.0, -half, length, half));
  const double poster_y = uniform(rng, -half + 0.45, half - 0.45);
  const Target target = target_on_wall(rng, length, poster_y, seed);
  const double side_room = half - options.robot.radius - options.min_clearance - 0.05;
  const double start_x = uniform(rng, 0.8, 1.6);
  const double start_y = uniform(rng, -side_room, side_room);
  scenario.robot.start = start_facing(rng, {start_x, start_y}, target.poster);
  const double first = start_x + 2.0;
  const double last = target.goal.x - 1.5;
  const int posts = uniform_int(rng, 0, 2);
  for (int i = 0; i < posts; ++i) {
    CylinderObstacle post;
    post.radius = uniform(rng, 0.08, 0.15);
    const double post_y = uniform(rng, -half + 0.3, half - 0.3);
    const double post_x = uniform(rng, first, last);
    post.center = {post_x, post_y};
    scenario.world.obstacles.emplace_back(post);
  }
  const int furniture = uniform_int(rng, 0, 3);
  add_wall_furniture(rng, scenario.world, furniture, half, {0.6, 1.5}, {0.3, 0.5}, {0.5, 1.2}, {first, last});
  scenario.world.posters.push_back(target.poster);
  scenario.mission.goal = target.goal;
  return scenario;
}

// [m] the dividing wall of the doorway layout.
constexpr double kWallThickness = 0.1;

Scenario doorway_draft(Rng& rng, std::uint64_t seed) {
  Scenario scenario;
  const double first_depth = uniform(rng, 3.0, 5.0);
  const double second_depth = uniform(rng, 4.0, 6.0);
  const double width = uniform(rng, 4.0, 7.0);
  const double half = 0.5 * width;
  const double door_width = uniform(rng, 0.9, 1.2);
  const double door_y = uniform(rng, -half + 1.0, half - 1.0);
  const double far_wall = first_depth + second_depth;
  scenario.world.walls.push_back(rectangle(0.0, -half, far_wall, half));
  // The dividing wall has a thickness: a laser in the doorway sees the jambs' faces, not a wall edge-on.
  scenario.world.walls.push_back(rectangle(first_depth - 0.5 * kWallThickness, -half, first_depth + 0.5 * kWallThickness,
                                           door_y - 0.5 * door_width));
  scenario.world.walls.push_back(rectangle(first_depth - 0.5 * kWallThickness, door_y + 0.5 * door_width,
                                           first_depth + 0.5 * kWallThickness, half));
  const double poster_offset = uniform(rng, -1.0, 1.0);
  const double poster_y = std::clamp(door_y + poster_offset, -half + 0.6, half - 0.6);
  const Target target = target_on_wall(rng, far_wall, poster_y, seed);
  // In the first room, on the line from the poster through the door, so that the poster is in view.
  const double start_x = uniform(rng, 0.8, first_depth - 1.2);
  const Eigen::Vector2d through_door =
      Eigen::Vector2d(first_depth, door_y) - target.poster.center.head<2>();
  const double along_door = (start_x - first_depth) / through_door.x();
  const double start_jitter = uniform(rng, -0.2, 0.2);
  const Eigen::Vector2d start(start_x, door_y + along_door * through_door.y() + start_jitter);
  scenario.robot.start = start_facing(rng, start, target.poster);
  if (uniform(rng, 0.0, 1.0) < 0.5) {  // an obstacle just behind the door, to one side of the way
    const double behind = uniform(rng, 0.9, 1.5);
    const double aside = uniform(rng, 0.35, 0.8);
    const int side = uniform_int(rng, 0, 1) == 0 ? -1 : 1;
    const double obstacle_radius = uniform(rng, 0.2, 0.35);
    scenario.world.obstacles.emplace_back(
        CylinderObstacle{{first_depth + behind, door_y + side * aside}, obstacle_radius, 0.8});
  }
  const int furniture = uniform_int(rng, 0, 3);
  add_wall_furniture(rng, scenario.world, furniture, half, {0.6, 1.5}, {0.3, 0.6}, {0.5, 1.2}, {0.6, far_wall - 0.6});
  scenario.world.posters.push_back(target.poster);
  scenario.mission.goal = target.goal;
  return scenario;
}

Scenario office_draft(Rng& rng, std::uint64_t seed) {
  Scenario scenario;
  const double depth = uniform(rng, 7.0, 11.0);
  const double width = uniform(rng, 6.0, 9.0);
  const double half = 0.5 * width;
  scenario.world.walls.push_back(rectangle(0.0, -half, depth, half));
  const double poster_y = uniform(rng, -half + 1.0, half - 1.0);
  const Target target = target_on_wall(rng, depth, poster_y, seed);
  const double start_x = uniform(rng, 0.8, 1.8);
  const double start_y = uniform(rng, -half + 1.0, half - 1.0);
  scenario.robot.start = start_facing(rng, {start_x, start_y}, target.poster);
  // Two desks across the straight way with a gap of 0.6–1.0 m between them, somewhere along it.
  const Eigen::Vector2d start = scenario.robot.start.translation();
  const Eigen::Vector2d way = target.goal.translation() - start;
  const Eigen::Vector2d across = Eigen::Vector2d(-way.y(), way.x()).normalized();
  const double along = uniform(rng, 0.35, 0.6);
  const double gap = uniform(rng, 0.6, 1.0);
  const double gap_offset = uniform(rng, -0.6, 0.6);
  const double desk_length = uniform(rng, 1.0, 1.6);
  const double desk_depth = uniform(rng, 0.6, 0.8);
  const Eigen::Vector2d gap_center = start + along * way + gap_offset * across;
  for (const int side : {-1, 1}) {
    BoxObstacle desk;
    desk.size = {desk_length, desk_depth};
    desk.yaw = file_angle(geometry::wrap_angle(std::atan2(across.y(), across.x())));
    desk.center = gap_center + side * (0.5 * gap + 0.5 * desk_length) * across;
    desk.height = 0.75;
    scenario.world.obstacles.emplace_back(desk);
  }
  const int shelves = uniform_int(rng, 1, 4);
  add_wall_furniture(rng, scenario.world, shelves, half, {0.8, 2.0}, {0.3, 0.5}, {1.8, 1.8}, {1.0, depth - 1.0});
  const int posts = uniform_int(rng, 0, 2);
  for (int i = 0; i < posts; ++i) {
    const double post_radius = uniform(rng, 0.08, 0.15);
    const double post_x = uniform(rng, 1.5, depth - 3.0);
    const double post_y = uniform(rng, -half + 0.8, half - 0.8);
    scenario.world.obstacles.emplace_back(CylinderObstacle{{post_x, post_y}, post_radius, 2.5});
  }
  scenario.world.posters.push_back(target.poster);
  scenario.mission.goal = target.goal;
  return scenario;
}

Scenario draft(Rng& rng, IndoorLayout layout, const IndoorOptions& options, std::uint64_t seed) {
  Scenario scenario = layout == IndoorLayout::corridor ? corridor_draft(rng, options, seed)
                      : layout == IndoorLayout::doorway ? doorway_draft(rng, seed)
                                                        : office_draft(rng, seed);
  scenario.name = std::string(to_string(layout)) + "_" + std::to_string(seed);
  const geometry::Pose2 start = scenario.robot.start;
  scenario.robot = options.robot;
  scenario.robot.start = start;
  scenario.sensors = options.sensors;
  scenario.world.texture_seed = seed;
  scenario.mission.landmark = "goal";
  scenario.mission.timeout_s = 180.0;
  return scenario;
}

}  // namespace

std::string_view to_string(IndoorLayout layout) {
  switch (layout) {
    case IndoorLayout::corridor:
      return "corridor";
    case IndoorLayout::doorway:
      return "doorway";
    case IndoorLayout::office:
      return "office";
  }
  return "corridor";
}

std::vector<std::string> indoor_layout_names() { return {"corridor", "doorway", "office"}; }

std::vector<std::string> random_layout_names() {
  return {"room", "corridor", "doorway", "office", "route", "people"};
}

std::string random_layout_list() {
  const std::vector<std::string> names = random_layout_names();
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i) {
    list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  }
  return list;
}

Scenario generate_random_scenario(std::uint64_t seed, std::string_view layout) {
  if (layout == "room") {
    return generate_scenario(seed);
  }
  if (layout == "route") {
    return generate_route_scenario(seed);
  }
  if (layout == "people") {
    return generate_people_scenario(seed);
  }
  for (const IndoorLayout indoor : {IndoorLayout::corridor, IndoorLayout::doorway, IndoorLayout::office}) {
    if (layout == to_string(indoor)) {
      return generate_indoor_scenario(seed, indoor);
    }
  }
  throw InputError("unknown scenario layout '" + std::string(layout) + "' (known: " + random_layout_list() + ")");
}

IndoorLayout indoor_layout_from_name(std::string_view name) {
  for (const IndoorLayout layout : {IndoorLayout::corridor, IndoorLayout::doorway, IndoorLayout::office}) {
    if (name == to_string(layout)) {
      return layout;
    }
  }
  throw InputError("unknown indoor layout '" + std::string(name) + "' (known: corridor, doorway, office)");
}

void IndoorOptions::validate() const {
  if (!(min_clearance >= 0.0 && min_clearance <= 1.0)) {
    throw InputError("indoor scenario options: min_clearance must be in [0, 1] m");
  }
  if (max_attempts < 1) {
    throw InputError("indoor scenario options: max_attempts must be ≥ 1");
  }
  if (!(robot.radius > 0.0)) {
    throw InputError("indoor scenario options: robot.radius must be > 0 m");
  }
}

std::vector<std::string> indoor_scenario_checks(const Scenario& scenario, double min_clearance) {
  std::vector<std::string> problems;
  const World& world = scenario.world;
  const double body = scenario.robot.radius + min_clearance;
  const Eigen::Vector2d start = scenario.robot.start.translation();
  const Eigen::Vector2d goal = scenario.mission.goal.translation();
  if (robot_clearance(world, start, scenario.robot.radius) < min_clearance) {
    problems.push_back("the start is closer than the margin to something");
  }
  if (robot_clearance(world, goal, scenario.robot.radius) < min_clearance) {
    problems.push_back("the goal is closer than the margin to something");
  }
  if (!detail::landmark_in_view(scenario, problems)) {
    return problems;
  }
  if (!has_free_path(world, start, goal, body, 0.05)) {
    problems.push_back("no way from start to goal for the robot with its margin");
  }
  return problems;
}

Scenario generate_indoor_scenario(std::uint64_t seed, IndoorLayout layout, const IndoorOptions& options) {
  options.validate();
  Rng rng(seed);
  for (int attempt = 0; attempt < options.max_attempts; ++attempt) {
    Scenario scenario = draft(rng, layout, options, seed);
    if (detail::passes(scenario, [&] { return indoor_scenario_checks(scenario, options.min_clearance); })) {
      if (options.make_textures) {
        detail::make_poster_textures(scenario);
      }
      return scenario;
    }
  }
  throw Error("generate_indoor_scenario: no valid " + std::string(to_string(layout)) + " scenario for seed " +
              std::to_string(seed) + " in " + std::to_string(options.max_attempts) + " attempts");
}

}  // namespace vsnav::sim
