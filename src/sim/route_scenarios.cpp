#include "vsnav/sim/route_scenarios.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "draft_shapes.hpp"
#include "random_draws.hpp"
#include "scenario_draft_checks.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/sim/camera_renderer.hpp"
#include "vsnav/sim/ground_truth.hpp"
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

// Each draw below is a statement of its own: the order in which a call's
// arguments are evaluated is the compiler's, and a seed must give the same
// scenario from every compiler.

constexpr double kWallThickness = 0.1;  // [m] the walls between rooms
constexpr double kPosterGap = 0.3;      // [m] at least this between a poster and a door or a corner

// One room of the row: its extent along x, and the door in the wall ahead (none
// in the last room).
struct Room {
  double x0 = 0.0;
  double x1 = 0.0;
  std::optional<double> door_y;  // [m] the door's centre
  double door_width = 0.0;       // [m]
};

// The thesis's poster scaled by 0.9–1.3, its texture procedural.
Poster drawn_poster(Rng &rng, std::string id, std::uint64_t image_seed) {
  Poster poster;
  poster.id = std::move(id);
  const double scale = uniform(rng, 0.9, 1.3);
  poster.width = 0.558 * scale;
  poster.height = 0.735 * scale;
  poster.image = "procedural:" + std::to_string(image_seed);
  return poster;
}

// A lateral position for a poster of `width` on the wall ahead of `room`,
// beside its door (or anywhere on the far wall): one of the free stretches of
// the wall, drawn.
double poster_y_on_wall_ahead(Rng &rng, const Room &room, double half, double width) {
  const double edge = kPosterGap + 0.5 * width;
  if (!room.door_y) {
    return uniform(rng, -half + edge + 0.3, half - edge - 0.3);
  }
  const double below = *room.door_y - 0.5 * room.door_width - edge;  // the stretch [−half + edge, below]
  const double above = *room.door_y + 0.5 * room.door_width + edge;  // the stretch [above, half − edge]
  const double below_length = below - (-half + edge);
  const double above_length = (half - edge) - above;
  const bool take_below = uniform(rng, 0.0, below_length + above_length) < below_length;
  const double along = uniform(rng, 0.0, 1.0);
  return take_below ? -half + edge + along * std::max(0.0, below_length) : above + along * std::max(0.0, above_length);
}

// The key view on the wall ahead: the poster on the wall's face towards the
// room, the pose 1.5–2.2 m in front of it (2.0–3.0 m for the last room's goal),
// looking at the wall (±8°).
RouteKeyView key_view_ahead(Rng &rng, const Room &room, double half, Poster poster, World &world) {
  const double face_x = room.door_y ? room.x1 - 0.5 * kWallThickness : room.x1;
  const double poster_y = poster_y_on_wall_ahead(rng, room, half, poster.width);
  const double poster_z = uniform(rng, 1.0, 1.4);
  poster.center = {face_x, poster_y, poster_z};
  poster.facing = pi;
  const double depth = room.door_y ? uniform(rng, 1.5, 2.2) : uniform(rng, 2.0, 3.0);
  const double offset = uniform(rng, -0.2, 0.2);
  const double heading = uniform(rng, -deg_to_rad(8.0), deg_to_rad(8.0));
  RouteKeyView key{poster.id, {face_x - depth, poster_y + offset, file_angle(heading)}};
  world.posters.push_back(std::move(poster));
  return key;
}

// The key view on a side wall of `room` (y = side · half), the pose 1.6–2.2 m
// from it, looking at it (±8°).
RouteKeyView key_view_aside(Rng &rng, const Room &room, double half, int side, Poster poster, World &world) {
  const double poster_x = uniform(rng, room.x0 + 1.0, room.x1 - 1.0);
  const double poster_z = uniform(rng, 1.0, 1.4);
  poster.center = {poster_x, side * half, poster_z};
  poster.facing = file_angle(-side * 0.5 * pi);
  const double depth = uniform(rng, 1.6, 2.2);
  const double offset = uniform(rng, -0.2, 0.2);
  const double jitter = uniform(rng, -deg_to_rad(8.0), deg_to_rad(8.0));
  RouteKeyView key{poster.id, {poster_x + offset, side * (half - depth), file_angle(side * 0.5 * pi + jitter)}};
  world.posters.push_back(std::move(poster));
  return key;
}

// An obstacle 0.4–0.6 of the way from `a` to `b`, up to 0.15 m to one side: a
// cylinder or a box, low enough (0.8 m) to leave the posters in view over it.
Obstacle obstacle_on_way(Rng &rng, const Eigen::Vector2d &a, const Eigen::Vector2d &b) {
  const Eigen::Vector2d way = b - a;
  const Eigen::Vector2d across = Eigen::Vector2d(-way.y(), way.x()).normalized();
  const double along = uniform(rng, 0.4, 0.6);
  const double aside = uniform(rng, -0.15, 0.15);
  const Eigen::Vector2d center = a + along * way + aside * across;
  if (uniform(rng, 0.0, 1.0) < 0.6) {
    const double radius = uniform(rng, 0.15, 0.3);
    return CylinderObstacle{center, radius, 0.8};
  }
  BoxObstacle box;
  const double length = uniform(rng, 0.3, 0.6);
  const double depth = uniform(rng, 0.3, 0.6);
  box.size = {length, depth};
  const double yaw = uniform(rng, -pi, pi);
  box.yaw = file_angle(yaw);
  box.center = center;
  box.height = 0.8;
  return box;
}

// [m] a way shorter than this gets no obstacle: the robot could not go round
// one and back onto it.
constexpr double kShortestObstructedWay = 1.5;

// 1–3 obstacles in `room`, each on one of `ways` (the straight moves between
// the room's entry and its key views) long enough to hold one; none when no way
// is.
void add_obstacles(Rng &rng, const std::vector<Eigen::Vector2d> &ways, World &world) {
  std::vector<std::size_t> long_ways;
  for (std::size_t i = 0; i + 1 < ways.size(); ++i) {
    if ((ways[i + 1] - ways[i]).norm() >= kShortestObstructedWay) {
      long_ways.push_back(i);
    }
  }
  const int count = uniform_int(rng, 1, 3);
  for (int k = 0; k < count && !long_ways.empty(); ++k) {
    const std::size_t way = long_ways[static_cast<std::size_t>(uniform_int(rng, 0, int(long_ways.size()) - 1))];
    world.obstacles.push_back(obstacle_on_way(rng, ways[way], ways[way + 1]));
  }
}

Scenario route_draft(Rng &rng, std::uint64_t seed) {
  Scenario scenario;
  const int room_count = uniform_int(rng, 2, 4);
  const double width = uniform(rng, 4.0, 6.0);
  const double half = 0.5 * width;
  std::vector<Room> rooms(static_cast<std::size_t>(room_count));
  double x = 0.0;
  for (Room &room : rooms) {
    room.x0 = x;
    room.x1 = x + (x == 0.0 ? uniform(rng, 4.5, 6.0) : uniform(rng, 4.0, 5.5));  // the first holds the start too
    x = room.x1;
  }
  scenario.world.walls.push_back(rectangle(0.0, -half, x, half));
  for (std::size_t i = 0; i + 1 < rooms.size(); ++i) {
    Room &room = rooms[i];
    room.door_width = uniform(rng, 0.9, 1.2);
    room.door_y = uniform(rng, -half + 0.9, half - 0.9);
    const double x0 = room.x1 - 0.5 * kWallThickness;
    const double x1 = room.x1 + 0.5 * kWallThickness;
    scenario.world.walls.push_back(rectangle(x0, -half, x1, *room.door_y - 0.5 * room.door_width));
    scenario.world.walls.push_back(rectangle(x0, *room.door_y + 0.5 * room.door_width, x1, half));
  }
  // 3–6 key views: one ahead in every room, one aside in `extra` rooms drawn
  // among them.
  const int key_count = uniform_int(rng, std::max(3, room_count), std::min(6, 2 * room_count));
  std::vector<bool> aside(rooms.size(), false);
  for (int extra = key_count - room_count; extra > 0;) {
    const auto room = static_cast<std::size_t>(uniform_int(rng, 0, room_count - 1));
    if (!aside[room]) {
      aside[room] = true;
      --extra;
    }
  }
  std::uint64_t image = seed * 8;
  for (std::size_t i = 0; i < rooms.size(); ++i) {
    if (aside[i]) {
      const int side = uniform_int(rng, 0, 1) == 0 ? -1 : 1;
      Poster poster = drawn_poster(rng, "poster_" + std::to_string(scenario.mission.route.size() + 1), image++);
      scenario.mission.route.push_back(key_view_aside(rng, rooms[i], half, side, std::move(poster), scenario.world));
    }
    const bool last = i + 1 == rooms.size();
    const std::string id = last ? "goal" : "poster_" + std::to_string(scenario.mission.route.size() + 1);
    Poster poster = drawn_poster(rng, id, image++);
    scenario.mission.route.push_back(key_view_ahead(rng, rooms[i], half, std::move(poster), scenario.world));
  }
  const Poster &first = scenario.world.posters.front();
  const double start_x = uniform(rng, 0.6, 1.2);
  const double start_y = uniform(rng, -half + 0.8, half - 0.8);
  scenario.robot.start = start_facing(rng, {start_x, start_y}, first);
  // The ways of each room: from where the robot enters it (the start, or just
  // past the door) to its key views.
  std::size_t key = 0;
  for (std::size_t i = 0; i < rooms.size(); ++i) {
    std::vector<Eigen::Vector2d> room_ways;
    room_ways.push_back(i == 0 ? scenario.robot.start.translation()
                               : Eigen::Vector2d(rooms[i].x0 + 0.6, *rooms[i - 1].door_y));
    for (int k = aside[i] ? 2 : 1; k > 0; --k) {
      room_ways.push_back(scenario.mission.route[key++].goal.translation());
    }
    add_obstacles(rng, room_ways, scenario.world);
  }
  scenario.mission.landmark = scenario.mission.route.back().landmark;
  scenario.mission.goal = scenario.mission.route.back().goal;
  scenario.mission.timeout_s = 60.0 * key_count;
  return scenario;
}

}  // namespace

std::vector<std::string> route_scenario_checks(const Scenario &scenario, double min_clearance) {
  std::vector<std::string> problems;
  const World &world = scenario.world;
  const double body = scenario.robot.radius + min_clearance;
  const geometry::PinholeCamera camera = scenario.sensors.camera.pinhole();
  const SensorMount &mount = scenario.sensors.camera.mount;
  if (robot_clearance(world, scenario.robot.start.translation(), scenario.robot.radius) < min_clearance) {
    problems.push_back("the start is closer than the margin to something");
  }
  Eigen::Vector2d from = scenario.robot.start.translation();
  for (std::size_t i = 0; i < scenario.mission.route.size(); ++i) {
    const RouteKeyView &key = scenario.mission.route[i];
    const std::string name = "key view " + std::to_string(i + 1);
    const Poster *poster = world.find_poster(key.landmark);
    if (poster == nullptr) {
      problems.push_back(name + ": '" + key.landmark + "' is not a poster of the world");
      continue;
    }
    if (robot_clearance(world, key.goal.translation(), scenario.robot.radius) < min_clearance) {
      problems.push_back(name + " is closer than the margin to something");
    }
    if (!poster_fully_visible(world, *poster, camera_pose_on_robot(key.goal, mount), camera, 2.0)) {
      problems.push_back(name + ": its landmark is not fully visible from it");
    }
    if (i == 0 &&
        !poster_fully_visible(world, *poster, camera_pose_on_robot(scenario.robot.start, mount), camera, 2.0)) {
      problems.push_back("the first landmark is not fully visible from the start");
    }
    if (!has_free_path(world, from, key.goal.translation(), body, 0.05)) {
      problems.push_back("no way to " + name + " for the robot with its margin");
    }
    from = key.goal.translation();
  }
  return problems;
}

Scenario generate_route_scenario(std::uint64_t seed, const IndoorOptions &options) {
  options.validate();
  Rng rng(seed);
  for (int attempt = 0; attempt < options.max_attempts; ++attempt) {
    Scenario scenario = route_draft(rng, seed);
    scenario.name = "route_" + std::to_string(seed);
    const geometry::Pose2 start = scenario.robot.start;
    scenario.robot = options.robot;
    scenario.robot.start = start;
    scenario.sensors = options.sensors;
    scenario.world.texture_seed = seed;
    scenario.navigator_yaml = "memory: {model: known-target}\n";
    if (detail::passes(scenario, [&] { return route_scenario_checks(scenario, options.min_clearance); })) {
      if (options.make_textures) {
        detail::make_poster_textures(scenario);
      }
      return scenario;
    }
  }
  throw Error("generate_route_scenario: no valid route for seed " + std::to_string(seed) + " in " +
              std::to_string(options.max_attempts) + " attempts");
}

}  // namespace vsnav::sim
