#include "vsnav/sim/route_scenarios.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "draft_shapes.hpp"
#include "random_draws.hpp"
#include "scenario_draft_checks.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/sim/camera_renderer.hpp"
#include "vsnav/sim/ground_truth.hpp"
#include "vsnav/sim/scenario_generator.hpp"
#include "vsnav/sim/shortest_path.hpp"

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

constexpr double kWallThickness = 0.1;                 // [m] the walls between rooms
constexpr double kPosterGap = 0.3;                     // [m] at least this between a poster and a door or a corner
constexpr double kMaxViewingAngle = deg_to_rad(55.0);  // [rad] off the poster's normal, from the start

// One room of the row: its extent along x, and the door in the wall ahead (none in the last room).
struct Room {
  double x0 = 0.0;
  double x1 = 0.0;
  std::optional<double> door_y;  // [m] the door's centre
  double door_width = 0.0;       // [m]
};

// The thesis's poster scaled by 0.9–1.3, its texture procedural, 1.0–1.4 m high.
Poster drawn_poster(Rng& rng, std::string id, std::uint64_t image_seed) {
  Poster poster;
  poster.id = std::move(id);
  const double scale = uniform(rng, 0.9, 1.3);
  poster.width = 0.558 * scale;
  poster.height = 0.735 * scale;
  poster.image = "procedural:" + std::to_string(image_seed);
  poster.center.z() = uniform(rng, 1.0, 1.4);
  return poster;
}

// The goal's poster on the far wall of the last room `room`, facing −x, 0.6 m or more from the corners.
Poster poster_on_far_wall(Rng& rng, const Room& room, double half, Poster poster) {
  const double edge = kPosterGap + 0.3 + 0.5 * poster.width;
  poster.center.x() = room.x1;
  poster.center.y() = uniform(rng, -half + edge, half - edge);
  poster.facing = pi;
  return poster;
}

// The poster beside the door of `room` on the wall's face towards it, facing −x, 0.3–0.6 m from the door's edge:
// on the side with room for it, either when both have.
Poster poster_beside_door(Rng& rng, const Room& room, double half, Poster poster) {
  const double gap = uniform(rng, 0.3, 0.6);
  const double offset = 0.5 * room.door_width + gap + 0.5 * poster.width;
  const bool below_fits = *room.door_y - offset - 0.5 * poster.width >= -half + kPosterGap;
  const bool above_fits = *room.door_y + offset + 0.5 * poster.width <= half - kPosterGap;
  const bool below = below_fits && (!above_fits || uniform_int(rng, 0, 1) == 0);
  poster.center.x() = room.x1 - 0.5 * kWallThickness;
  poster.center.y() = *room.door_y + (below ? -offset : offset);
  poster.facing = pi;
  return poster;
}

// The key view before the door of `room`: on the door's axis (±0.1 m), 1.2–1.8 m before it, looking at `poster`
// beside the door (±5°).
RouteKeyView key_view_before_door(Rng& rng, const Room& room, const Poster& poster) {
  const double before = uniform(rng, 1.2, 1.8);
  const double aside = uniform(rng, -0.1, 0.1);
  const Eigen::Vector2d position(room.x1 - 0.5 * kWallThickness - before, *room.door_y + aside);
  const Eigen::Vector2d to_poster = poster.center.head<2>() - position;
  const double jitter = uniform(rng, -deg_to_rad(5.0), deg_to_rad(5.0));
  const double heading = geometry::wrap_angle(std::atan2(to_poster.y(), to_poster.x()) + jitter);
  return {poster.id, {position.x(), position.y(), file_angle(heading)}};
}

// The goal, 2.0–3.0 m in front of `poster` on the far wall, ±0.2 m aside, looking at the wall (±8°).
RouteKeyView goal_key_view(Rng& rng, const Poster& poster) {
  const double depth = uniform(rng, 2.0, 3.0);
  const double offset = uniform(rng, -0.2, 0.2);
  const double heading = uniform(rng, -deg_to_rad(8.0), deg_to_rad(8.0));
  return {poster.id, {poster.center.x() - depth, poster.center.y() + offset, file_angle(heading)}};
}

// The key view on a side wall of `room` (y = side · half): the poster on it, the pose 1.6–2.2 m from it, ±0.2 m
// along it, looking at it (±8°).
RouteKeyView key_view_aside(Rng& rng, const Room& room, double half, int side, Poster poster, World& world) {
  const double poster_x = uniform(rng, room.x0 + 1.0, room.x1 - 1.0);
  poster.center.x() = poster_x;
  poster.center.y() = side * half;
  poster.facing = file_angle(-side * 0.5 * pi);
  const double depth = uniform(rng, 1.6, 2.2);
  const double offset = uniform(rng, -0.2, 0.2);
  const double jitter = uniform(rng, -deg_to_rad(8.0), deg_to_rad(8.0));
  RouteKeyView key{poster.id, {poster_x + offset, side * (half - depth), file_angle(side * 0.5 * pi + jitter)}};
  world.posters.push_back(std::move(poster));
  return key;
}

// An obstacle 0.4–0.6 of the way from `a` to `b`, up to 0.15 m to one side: a cylinder or a box, low enough
// (0.8 m) to leave the posters in view over it.
Obstacle obstacle_on_way(Rng& rng, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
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

// [m] obstacles stand at least this far from the key views at the ends of their way (the thesis's obstacle stands
// mid-way on a 4 m approach): one just before a key view leaves no room to come back onto the way.
constexpr double kKeyViewKeepClear = 1.3;
// [m] … and at least this far (along x) from the walls across the row: doors and the posters beside them stay
// clear.
constexpr double kWallKeepClear = 1.0;
// [m] the shortest part of a way that can hold an obstacle, once both keep-clear distances are taken off
constexpr double kShortestObstructedPart = 0.2;

// The part of the straight move from `a` to `b` that may hold an obstacle in `room`: kKeyViewKeepClear from
// both ends, inside the room kWallKeepClear from its walls across the row; nothing when it is shorter than
// kShortestObstructedPart.
std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> way_in_room(const Room& room, const Eigen::Vector2d& a,
                                                                      const Eigen::Vector2d& b) {
  const Eigen::Vector2d way = b - a;
  const double length = way.norm();
  if (length <= 2.0 * kKeyViewKeepClear) {
    return std::nullopt;
  }
  double t0 = kKeyViewKeepClear / length;
  double t1 = 1.0 - t0;
  const double lo = room.x0 + kWallKeepClear;
  const double hi = room.x1 - kWallKeepClear;
  if (std::abs(way.x()) > 1e-9) {
    const double enter = (lo - a.x()) / way.x();
    const double leave = (hi - a.x()) / way.x();
    t0 = std::max(t0, std::min(enter, leave));
    t1 = std::min(t1, std::max(enter, leave));
  } else if (a.x() < lo || a.x() > hi) {
    return std::nullopt;
  }
  if (t1 <= t0 || (t1 - t0) * length < kShortestObstructedPart) {
    return std::nullopt;
  }
  return std::make_pair(Eigen::Vector2d(a + t0 * way), Eigen::Vector2d(a + t1 * way));
}

// 1–3 obstacles in each room, each on the part in the room of one of the route's straight moves (start → first
// key view → …) long enough to hold one; none in a room without such a part.
void add_obstacles(Rng& rng, const std::vector<Room>& rooms, const std::vector<Eigen::Vector2d>& ways, World& world) {
  for (const Room& room : rooms) {
    std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> room_ways;
    for (std::size_t i = 0; i + 1 < ways.size(); ++i) {
      if (const auto part = way_in_room(room, ways[i], ways[i + 1])) {
        room_ways.push_back(*part);
      }
    }
    const int count = uniform_int(rng, 1, 3);
    for (int k = 0; k < count && !room_ways.empty(); ++k) {
      const auto pick = static_cast<std::size_t>(uniform_int(rng, 0, static_cast<int>(room_ways.size()) - 1));
      world.obstacles.push_back(obstacle_on_way(rng, room_ways[pick].first, room_ways[pick].second));
    }
  }
}

// 2–4 rooms in a row, 4–6 m wide, each door within 0.6 m (across) of the one before.
std::vector<Room> drawn_rooms(Rng& rng, double half) {
  const int count = uniform_int(rng, 2, 4);
  std::vector<Room> rooms(static_cast<std::size_t>(count));
  double x = 0.0;
  for (Room& room : rooms) {
    room.x0 = x;
    room.x1 = x + (x == 0.0 ? uniform(rng, 4.5, 6.0) : uniform(rng, 4.0, 5.5));  // the first holds the start too
    x = room.x1;
  }
  const double door_range = half - 0.9;
  for (std::size_t i = 0; i + 1 < rooms.size(); ++i) {
    rooms[i].door_width = uniform(rng, 0.9, 1.2);
    const double shift = i == 0 ? uniform(rng, -door_range, door_range) : uniform(rng, -0.6, 0.6);
    rooms[i].door_y = std::clamp(i == 0 ? shift : *rooms[i - 1].door_y + shift, -door_range, door_range);
  }
  return rooms;
}

void add_walls(const std::vector<Room>& rooms, double half, World& world) {
  world.walls.push_back(rectangle(0.0, -half, rooms.back().x1, half));
  for (const Room& room : rooms) {
    if (room.door_y) {
      const double x0 = room.x1 - 0.5 * kWallThickness;
      const double x1 = room.x1 + 0.5 * kWallThickness;
      world.walls.push_back(rectangle(x0, -half, x1, *room.door_y - 0.5 * room.door_width));
      world.walls.push_back(rectangle(x0, *room.door_y + 0.5 * room.door_width, x1, half));
    }
  }
}

Scenario route_draft(Rng& rng, std::uint64_t seed) {
  Scenario scenario;
  const double width = uniform(rng, 4.0, 6.0);
  const double half = 0.5 * width;
  const std::vector<Room> rooms = drawn_rooms(rng, half);
  add_walls(rooms, half, scenario.world);
  const int room_count = static_cast<int>(rooms.size());
  std::uint64_t image = seed * 8;
  // 3–6 key views: one before every door and the goal, and one aside in `extra` rooms drawn among them.
  const int key_count = uniform_int(rng, std::max(3, room_count), std::min(6, 2 * room_count));
  std::vector<bool> aside(rooms.size(), false);
  for (int extra = key_count - room_count; extra > 0;) {
    const auto room = static_cast<std::size_t>(uniform_int(rng, 0, room_count - 1));
    if (!aside[room]) {
      aside[room] = true;
      --extra;
    }
  }
  for (std::size_t i = 0; i < rooms.size(); ++i) {
    if (aside[i]) {
      const int side = uniform_int(rng, 0, 1) == 0 ? -1 : 1;
      Poster poster = drawn_poster(rng, "side_" + std::to_string(i + 1), image++);
      scenario.mission.route.push_back(key_view_aside(rng, rooms[i], half, side, std::move(poster), scenario.world));
    }
    const bool last = i + 1 == rooms.size();
    Poster poster = drawn_poster(rng, last ? "goal" : "door_" + std::to_string(i + 1), image++);
    poster = last ? poster_on_far_wall(rng, rooms[i], half, std::move(poster))
                  : poster_beside_door(rng, rooms[i], half, std::move(poster));
    scenario.mission.route.push_back(last ? goal_key_view(rng, poster) : key_view_before_door(rng, rooms[i], poster));
    scenario.world.posters.push_back(std::move(poster));
  }
  const Poster& first = *scenario.world.find_poster(scenario.mission.route.front().landmark);
  const double start_x = uniform(rng, 0.6, 1.2);
  const double start_y = uniform(rng, -0.5, 0.5);
  const double door_range = half - 0.9;
  scenario.robot.start =
      start_facing(rng, {start_x, std::clamp(*rooms.front().door_y + start_y, -door_range, door_range)}, first);
  std::vector<Eigen::Vector2d> ways{scenario.robot.start.translation()};
  for (const RouteKeyView& key : scenario.mission.route) {
    ways.push_back(key.goal.translation());
  }
  add_obstacles(rng, rooms, ways, scenario.world);
  scenario.mission.landmark = scenario.mission.route.back().landmark;
  scenario.mission.goal = scenario.mission.route.back().goal;
  scenario.mission.timeout_s = 60.0 * key_count;
  return scenario;
}

// [rad] the angle between `poster`'s normal and the direction from it to `point`.
double viewing_angle(const Poster& poster, const Eigen::Vector2d& point) {
  const Eigen::Vector2d to_point = (point - poster.center.head<2>()).normalized();
  return std::acos(std::clamp(to_point.dot(poster.normal()), -1.0, 1.0));
}

}  // namespace

std::vector<std::string> route_scenario_checks(const Scenario& scenario, double min_clearance) {
  std::vector<std::string> problems;
  const World& world = scenario.world;
  World walls_only = world;
  walls_only.obstacles.clear();
  const double body = scenario.robot.radius + min_clearance;
  const geometry::PinholeCamera camera = scenario.sensors.camera.pinhole();
  const SensorMount& mount = scenario.sensors.camera.mount;
  if (robot_clearance(world, scenario.robot.start.translation(), scenario.robot.radius) < min_clearance) {
    problems.push_back("the start is closer than the margin to something");
  }
  Eigen::Vector2d from = scenario.robot.start.translation();
  for (std::size_t i = 0; i < scenario.mission.route.size(); ++i) {
    const RouteKeyView& key = scenario.mission.route[i];
    const std::string name = "key view " + std::to_string(i + 1);
    const Poster* poster = world.find_poster(key.landmark);
    if (poster == nullptr) {
      problems.push_back(name + ": '" + key.landmark + "' is not a poster of the world");
      continue;
    }
    const Eigen::Vector2d to = key.goal.translation();
    if (robot_clearance(world, to, scenario.robot.radius) < min_clearance) {
      problems.push_back(name + " is closer than the margin to something");
    }
    if (!poster_fully_visible(world, *poster, camera_pose_on_robot(key.goal, mount), camera, 2.0)) {
      problems.push_back(name + ": its landmark is not fully visible from it");
    }
    if (i == 0 &&
        (!poster_fully_visible(world, *poster, camera_pose_on_robot(scenario.robot.start, mount), camera, 2.0) ||
         viewing_angle(*poster, scenario.robot.start.translation()) > kMaxViewingAngle)) {
      problems.push_back("the first landmark is not fully visible from the start, within 55° of its normal");
    }
    if (segment_clearance(walls_only, from, to) < body) {
      problems.push_back("the straight way to " + name + " meets a wall");
    }
    if (!has_free_path(world, from, to, body, 0.05)) {
      problems.push_back("no way to " + name + " for the robot with its margin");
    }
    from = to;
  }
  if (world.obstacles.empty()) {
    problems.push_back("no obstacle on the way");
  }
  return problems;
}

Scenario generate_route_scenario(std::uint64_t seed, const IndoorOptions& options) {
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
    scenario.navigator_yaml = "memory: {model: known-target}\nheading: {forward_speed: 0.2}\n";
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
