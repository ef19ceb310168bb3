#include "vsnav/sim/scenario_generator.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <random>

#include "random_draws.hpp"
#include "scenario_draft_checks.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/polyline.hpp"
#include "vsnav/sim/ground_truth.hpp"
#include "vsnav/sim/procedural_texture.hpp"
#include "vsnav/sim/ray_intersection.hpp"

namespace vsnav::sim {

namespace {

using geometry::deg_to_rad;
using geometry::pi;
using geometry::Pose2;
using detail::Rng;
using detail::uniform;
using detail::uniform_int;

// The offset contour at `clearance` around an obstacle's footprint, counter-clockwise, sampled `step` apart.
std::vector<Eigen::Vector2d> offset_contour(const Obstacle& obstacle, double clearance, double step) {
  std::vector<Eigen::Vector2d> contour;
  const auto arc = [&](const Eigen::Vector2d& center, double radius, double from, double sweep) {
    const int pieces = std::max(1, static_cast<int>(std::ceil(std::abs(sweep) * radius / step)));
    for (int k = 0; k < pieces; ++k) {
      const double angle = from + sweep * k / pieces;
      contour.push_back(center + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
    }
  };
  if (const auto* cylinder = std::get_if<CylinderObstacle>(&obstacle)) {
    arc(cylinder->center, cylinder->radius + clearance, 0.0, 2.0 * pi);
    return contour;
  }
  // A rounded rectangle: around each corner a quarter circle, then straight along the next side.
  const auto& box = std::get<BoxObstacle>(obstacle);
  const auto corners = box.footprint();
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d& corner = corners[k];
    const Eigen::Vector2d& next = corners[(k + 1) % 4];
    const Eigen::Vector2d along = (next - corner).normalized();
    const Eigen::Vector2d outward(along.y(), -along.x());  // right of a counter-clockwise side
    const double outward_angle = std::atan2(outward.y(), outward.x());
    arc(corner, clearance, outward_angle - 0.5 * pi, 0.5 * pi);
    const double length = (next - corner).norm();
    const int pieces = std::max(1, static_cast<int>(std::ceil(length / step)));
    for (int i = 0; i < pieces; ++i) {
      contour.push_back(corner + clearance * outward + along * (length * i / pieces));
    }
  }
  return contour;
}

// Rotates a canonical layout by quarter turns about the origin, exactly.
Eigen::Vector2d quarter_turns(const Eigen::Vector2d& p, int turns) {
  Eigen::Vector2d q = p;
  for (int k = 0; k < turns; ++k) {
    q = Eigen::Vector2d(-q.y(), q.x());
  }
  return q;
}

Obstacle turned(Obstacle obstacle, int turns) {
  std::visit(
      [&](auto& shape) {
        shape.center = quarter_turns(shape.center, turns);
        if constexpr (std::is_same_v<std::decay_t<decltype(shape)>, BoxObstacle>) {
          shape.yaw = geometry::wrap_angle(shape.yaw + turns * 0.5 * pi);
        }
      },
      obstacle);
  return obstacle;
}

Obstacle random_obstacle(Rng& rng, const Eigen::Vector2d& center, double across_direction) {
  if (uniform(rng, 0.0, 1.0) < 0.4) {
    return CylinderObstacle{center, uniform(rng, 0.25, 0.5), uniform(rng, 0.45, 0.8)};
  }
  BoxObstacle box;
  box.center = center;
  box.size = {uniform(rng, 0.3, 0.8), uniform(rng, 0.6, 1.4)};  // thin along the way, wide across it
  box.yaw = geometry::wrap_angle(across_direction + uniform(rng, -deg_to_rad(25.0), deg_to_rad(25.0)));
  box.height = uniform(rng, 0.45, 0.8);
  return box;
}

double footprint_radius(const Obstacle& obstacle) {
  if (const auto* cylinder = std::get_if<CylinderObstacle>(&obstacle)) {
    return cylinder->radius;
  }
  return 0.5 * std::get<BoxObstacle>(obstacle).size.norm();
}

// One draft of a scenario, not yet checked.
Scenario draft(Rng& rng, const GeneratorOptions& options, std::uint64_t seed) {
  Scenario scenario;
  scenario.name = "random_" + std::to_string(seed);
  scenario.robot = options.robot;
  scenario.sensors = options.sensors;
  World& world = scenario.world;
  world.texture_seed = seed;

  // Canonical layout: the room is [0, depth] × [−width/2, width/2] with the poster on the wall x = depth.
  const double depth = uniform(rng, options.room_min, options.room_max);
  const double width = uniform(rng, options.room_min, options.room_max);
  const double half = 0.5 * width;
  Poster poster;
  poster.id = "goal";
  const double scale = uniform(rng, 0.9, 1.3);
  poster.width = 0.558 * scale;
  poster.height = 0.735 * scale;
  const double poster_y = uniform(rng, -half + 0.8, half - 0.8);
  poster.center = {depth, poster_y, uniform(rng, 1.0, 1.4)};
  poster.facing = pi;
  poster.image = "procedural:" + std::to_string(seed);

  // Each draw in a statement of its own, here and below: the order in which a call's arguments (or the operands of
  // +) are evaluated is the compiler's, and a seed must give the same scenario from every compiler. The order is
  // the one gcc took (the last argument first), which generated the scenarios before.
  const double goal_offset = uniform(rng, -0.3, 0.3);
  const double goal_depth = uniform(rng, options.goal_distance_min, options.goal_distance_max);
  const Eigen::Vector2d goal(depth - goal_depth, poster_y + goal_offset);
  const double goal_heading = uniform(rng, -deg_to_rad(10.0), deg_to_rad(10.0));
  const double start_distance = uniform(rng, options.start_distance_min, options.start_distance_max);
  const double bearing = pi + uniform(rng, -deg_to_rad(45.0), deg_to_rad(45.0));
  const Eigen::Vector2d start = goal + start_distance * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
  const Eigen::Vector2d to_poster = poster.center.head<2>() - start;
  const double start_heading =
      std::atan2(to_poster.y(), to_poster.x()) + uniform(rng, -deg_to_rad(10.0), deg_to_rad(10.0));

  // The first obstacle lies across the straight way; the others anywhere else.
  const Eigen::Vector2d way = goal - start;
  const Eigen::Vector2d way_left = Eigen::Vector2d(-way.y(), way.x()).normalized();
  const double way_angle = std::atan2(way.y(), way.x());
  std::vector<Obstacle> obstacles;
  const double across = uniform(rng, -0.15, 0.15);
  const double along = uniform(rng, 0.35, 0.65);
  obstacles.emplace_back(random_obstacle(rng, start + along * way + across * way_left, way_angle));
  const int count = uniform_int(rng, options.obstacles_min, options.obstacles_max);
  for (int tries = 0; static_cast<int>(obstacles.size()) < count && tries < 50; ++tries) {
    const double center_y = uniform(rng, -half + 0.5, half - 0.5);
    const Eigen::Vector2d center(uniform(rng, 0.5, depth - 0.5), center_y);
    Obstacle candidate = random_obstacle(rng, center, uniform(rng, -pi, pi));
    const double reach = footprint_radius(candidate);
    bool apart = (center - start).norm() > reach + options.robot.radius + 0.5 &&
                 (center - goal).norm() > reach + options.robot.radius + 0.5;
    for (const Obstacle& placed : obstacles) {
      // Obstacles more than one robot diameter and a detour apart (THESIS §5 assumes them far apart).
      apart = apart && (center - std::visit([](const auto& s) { return s.center; }, placed)).norm() >
                           reach + footprint_radius(placed) + 2.0 * (options.robot.radius + options.detour_clearance);
    }
    if (apart) {
      obstacles.emplace_back(candidate);
    }
  }

  const int turns = uniform_int(rng, 0, 3);
  const double turn_angle = turns * 0.5 * pi;
  std::vector<Eigen::Vector2d> walls{{0.0, -half}, {depth, -half}, {depth, half}, {0.0, half}, {0.0, -half}};
  for (auto& corner : walls) {
    corner = quarter_turns(corner, turns);
  }
  world.walls.push_back(walls);
  // Every angle is one a scenario file holds exactly (file_angle, at most an ulp or two from the draw), so that
  // the saved scenario reruns this one's missions to the last bit.
  const auto file_heading = [](double angle) { return file_angle(geometry::wrap_angle(angle)); };
  const Eigen::Vector2d poster_xy = quarter_turns(poster.center.head<2>(), turns);
  poster.center = {poster_xy.x(), poster_xy.y(), poster.center.z()};
  poster.facing = file_heading(poster.facing + turn_angle);
  world.posters.push_back(poster);
  for (const Obstacle& obstacle : obstacles) {
    Obstacle placed = turned(obstacle, turns);
    if (auto* box = std::get_if<BoxObstacle>(&placed)) {
      box->yaw = file_heading(box->yaw);
    }
    world.obstacles.emplace_back(placed);
  }
  const Eigen::Vector2d start_turned = quarter_turns(start, turns);
  const Eigen::Vector2d goal_turned = quarter_turns(goal, turns);
  scenario.robot.start = {start_turned.x(), start_turned.y(), file_heading(start_heading + turn_angle)};
  scenario.mission.landmark = poster.id;
  scenario.mission.goal = {goal_turned.x(), goal_turned.y(), file_heading(goal_heading + turn_angle)};
  scenario.mission.timeout_s = 180.0;
  return scenario;
}

}  // namespace

void GeneratorOptions::validate() const {
  const auto require = [](bool condition, const std::string& message) {
    if (!condition) {
      throw InputError("scenario generator options: " + message);
    }
  };
  require(room_min >= 4.0 && room_max >= room_min && room_max <= 100.0, "room sizes must satisfy 4 ≤ room_min ≤ room_max ≤ 100 m");
  require(start_distance_min > 0.0 && start_distance_max >= start_distance_min,
          "start distances must satisfy 0 < start_distance_min ≤ start_distance_max");
  require(goal_distance_min > 0.0 && goal_distance_max >= goal_distance_min,
          "goal distances must satisfy 0 < goal_distance_min ≤ goal_distance_max");
  require(obstacles_min >= 1 && obstacles_max >= obstacles_min && obstacles_max <= 20,
          "obstacle counts must satisfy 1 ≤ obstacles_min ≤ obstacles_max ≤ 20");
  require(detour_clearance > 0.0, "detour_clearance must be > 0 m");
  require(min_clearance >= 0.0 && min_clearance <= 1.0, "min_clearance must be in [0, 1] m");
  require(max_attempts >= 1, "max_attempts must be ≥ 1");
  require(robot.radius > 0.0, "robot.radius must be > 0 m");
}

std::vector<Pose2> detour_poses(const Obstacle& obstacle, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                                double clearance, bool counter_clockwise, double step) {
  const std::vector<Eigen::Vector2d> contour = offset_contour(obstacle, clearance, step);
  const int n = static_cast<int>(contour.size());
  const Eigen::Vector2d way = goal - start;
  // Where the straight way first meets the contour.
  double first_t = std::numeric_limits<double>::infinity();
  int first_edge = -1;
  for (int i = 0; i < n; ++i) {
    const auto hit = intersect_ray_segment(start, way, contour[i], contour[(i + 1) % n]);
    if (hit && hit->t <= 1.0 && hit->t < first_t) {
      first_t = hit->t;
      first_edge = i;
    }
  }
  if (first_edge < 0) {
    return {};
  }
  std::vector<Pose2> poses;
  const Eigen::Vector2d way_direction = way.normalized();
  const double parallel = std::cos(deg_to_rad(2.0));
  int index = counter_clockwise ? (first_edge + 1) % n : first_edge;
  Eigen::Vector2d position = start + first_t * way;
  for (int visited = 0; visited < n; ++visited) {
    const Eigen::Vector2d heading = (contour[index] - position).normalized();
    if (heading.allFinite()) {
      poses.push_back({position.x(), position.y(), std::atan2(heading.y(), heading.x())});
      if (heading.dot(way_direction) >= parallel) {
        break;
      }
    }
    position = contour[index];
    index = counter_clockwise ? (index + 1) % n : (index + n - 1) % n;
  }
  return poses;
}

bool has_free_path(const World& world, const Eigen::Vector2d& from, const Eigen::Vector2d& to, double radius,
                   double cell) {
  const std::vector<WallSegment> walls = world.wall_segments();
  Eigen::Vector2d lo = from.cwiseMin(to);
  Eigen::Vector2d hi = from.cwiseMax(to);
  for (const WallSegment& wall : walls) {
    lo = lo.cwiseMin(wall.a).cwiseMin(wall.b);
    hi = hi.cwiseMax(wall.a).cwiseMax(wall.b);
  }
  const int columns = static_cast<int>(std::ceil((hi.x() - lo.x()) / cell)) + 1;
  const int rows = static_cast<int>(std::ceil((hi.y() - lo.y()) / cell)) + 1;
  const double needed = radius + 0.5 * cell;
  const auto center_of = [&](int c, int r) { return Eigen::Vector2d(lo.x() + c * cell, lo.y() + r * cell); };
  const auto free_at = [&](const Eigen::Vector2d& p) {
    for (const WallSegment& wall : walls) {
      if (geometry::point_segment_distance(p, wall.a, wall.b) < needed) {
        return false;
      }
    }
    for (const Obstacle& obstacle : world.obstacles) {
      if (signed_distance_to_obstacle(p, obstacle) < needed) {
        return false;
      }
    }
    return true;
  };
  const auto cell_of = [&](const Eigen::Vector2d& p) {
    return std::pair<int, int>(static_cast<int>(std::lround((p.x() - lo.x()) / cell)),
                               static_cast<int>(std::lround((p.y() - lo.y()) / cell)));
  };
  const auto [start_c, start_r] = cell_of(from);
  const auto [goal_c, goal_r] = cell_of(to);
  if (!free_at(from) || !free_at(to) || !free_at(center_of(start_c, start_r)) || !free_at(center_of(goal_c, goal_r))) {
    return false;
  }
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(columns) * rows, 0);
  std::deque<std::pair<int, int>> frontier{{start_c, start_r}};
  seen[static_cast<std::size_t>(start_r) * columns + start_c] = 1;
  while (!frontier.empty()) {
    const auto [c, r] = frontier.front();
    frontier.pop_front();
    if (c == goal_c && r == goal_r) {
      return true;
    }
    for (const auto& [dc, dr] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
      const int nc = c + dc;
      const int nr = r + dr;
      if (nc < 0 || nr < 0 || nc >= columns || nr >= rows) {
        continue;
      }
      auto& mark = seen[static_cast<std::size_t>(nr) * columns + nc];
      if (mark == 0) {
        mark = free_at(center_of(nc, nr)) ? 1 : 2;
        if (mark == 1) {
          frontier.emplace_back(nc, nr);
        }
      }
    }
  }
  return false;
}

std::vector<std::string> scenario_checks(const Scenario& scenario, double detour_clearance) {
  std::vector<std::string> problems;
  const World& world = scenario.world;
  const double radius = scenario.robot.radius;
  const Eigen::Vector2d start = scenario.robot.start.translation();
  const Eigen::Vector2d goal = scenario.mission.goal.translation();
  if (robot_clearance(world, start, radius) <= 0.0) {
    problems.push_back("the start is not free");
  }
  if (robot_clearance(world, goal, radius) <= 0.0) {
    problems.push_back("the goal is not free");
  }
  if (!detail::landmark_in_view(scenario, problems)) {
    return problems;
  }
  const Poster* poster = world.find_poster(scenario.mission.landmark);
  const geometry::PinholeCamera camera = scenario.sensors.camera.pinhole();
  const SensorMount& mount = scenario.sensors.camera.mount;
  // The first obstacle the robot would hit going straight.
  const Obstacle* blocking = nullptr;
  double blocking_along = std::numeric_limits<double>::infinity();
  for (const Obstacle& obstacle : world.obstacles) {
    if (segment_obstacle_distance(start, goal, obstacle) < radius) {
      const Eigen::Vector2d center = std::visit([](const auto& s) { return s.center; }, obstacle);
      const double along = (center - start).dot((goal - start).normalized());
      if (along < blocking_along) {
        blocking_along = along;
        blocking = &obstacle;
      }
    }
  }
  if (blocking == nullptr) {
    problems.push_back("no obstacle lies across the straight way from start to goal");
  } else {
    for (const bool counter_clockwise : {true, false}) {
      const auto poses = detour_poses(*blocking, start, goal, radius + detour_clearance, counter_clockwise);
      const bool loses_view = std::any_of(poses.begin(), poses.end(), [&](const Pose2& pose) {
        return poster_out_of_view(*poster, camera_pose_on_robot(pose, mount), camera);
      });
      if (!loses_view) {
        problems.push_back(std::string("going round the obstacle ") +
                           (counter_clockwise ? "counter-clockwise" : "clockwise") +
                           " never takes the landmark out of the field of view");
      }
    }
  }
  if (!has_free_path(world, start, goal, radius)) {
    problems.push_back("no collision-free path from start to goal for the robot's radius");
  }
  return problems;
}

Scenario generate_scenario(std::uint64_t seed, const GeneratorOptions& options) {
  options.validate();
  Rng rng(seed);
  for (int attempt = 0; attempt < options.max_attempts; ++attempt) {
    Scenario scenario = draft(rng, options, seed);
    const auto checks = [&] {
      std::vector<std::string> problems = scenario_checks(scenario, options.detour_clearance);
      const double radius = scenario.robot.radius;
      if (robot_clearance(scenario.world, scenario.robot.start.translation(), radius) < options.min_clearance ||
          robot_clearance(scenario.world, scenario.mission.goal.translation(), radius) < options.min_clearance) {
        problems.push_back("the start or the goal is closer than the margin to something");
      }
      return problems;
    };
    if (detail::passes(scenario, checks)) {
      if (options.make_textures) {
        detail::make_poster_textures(scenario);
      }
      return scenario;
    }
  }
  throw Error("generate_scenario: no valid scenario for seed " + std::to_string(seed) + " in " +
              std::to_string(options.max_attempts) + " attempts; widen the generator options");
}

}  // namespace vsnav::sim
