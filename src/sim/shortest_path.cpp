#include "vsnav/sim/shortest_path.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <queue>
#include <string>
#include <utility>

#include "vsnav/error.hpp"
#include "vsnav/geometry/polyline.hpp"

namespace vsnav::sim {

namespace {

// [m] slack on the clearance tests: the polygon's edges touch the radius-r circle only up to rounding.
constexpr double kClearanceTolerance = 1e-9;

// Whether [a, b] and [c, d] cross at a point inside both (touching and collinear overlaps give a zero
// point-to-segment distance, which segment_distance already sees).
bool segments_cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                    const Eigen::Vector2d& d) {
  const double abc = geometry::signed_triangle_area(a, b, c);
  const double abd = geometry::signed_triangle_area(a, b, d);
  const double cda = geometry::signed_triangle_area(c, d, a);
  const double cdb = geometry::signed_triangle_area(c, d, b);
  return ((abc > 0.0 && abd < 0.0) || (abc < 0.0 && abd > 0.0)) && ((cda > 0.0 && cdb < 0.0) || (cda < 0.0 && cdb > 0.0));
}

double segment_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                        const Eigen::Vector2d& d) {
  if (segments_cross(a, b, c, d)) {
    return 0.0;
  }
  return std::min({geometry::point_segment_distance(a, c, d), geometry::point_segment_distance(b, c, d),
                   geometry::point_segment_distance(c, a, b), geometry::point_segment_distance(d, a, b)});
}

void check_point(const Eigen::Vector2d& point, const std::string& name) {
  if (!point.allFinite()) {
    throw InputError("shortest_free_path: " + name + " must be finite");
  }
}

}  // namespace

void ShortestPathParams::validate() const {
  if (corner_sides < 8 || corner_sides > 1024) {
    throw ConfigError("corner_sides", "must be in [8, 1024], got " + std::to_string(corner_sides));
  }
}

double segment_clearance(const World& world, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const WallSegment& wall : world.wall_segments()) {
    nearest = std::min(nearest, segment_distance(a, b, wall.a, wall.b));
  }
  for (const Obstacle& obstacle : world.obstacles) {
    nearest = std::min(nearest, segment_obstacle_distance(a, b, obstacle));
  }
  return nearest;
}

std::optional<FreePath> shortest_free_path(const World& world, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                           double radius, const ShortestPathParams& params) {
  params.validate();
  check_point(from, "the start");
  check_point(to, "the goal");
  if (!std::isfinite(radius) || radius <= 0.0) {
    throw InputError("shortest_free_path: the robot radius must be finite and > 0 m, got " + std::to_string(radius));
  }
  const double needed = radius - kClearanceTolerance;
  const auto point_free = [&](const Eigen::Vector2d& p) { return distance_to_nearest_surface(world, p) >= needed; };
  if (!point_free(from) || !point_free(to)) {
    return std::nullopt;
  }

  // Nodes: the start, the goal, then the vertices of the polygons circumscribed about every corner's circle.
  // The factor puts each edge's midpoint on the circle (and a hair outside, for rounding).
  std::vector<Eigen::Vector2d> nodes{from, to};
  const int sides = params.corner_sides;
  const double circumscribe = (1.0 + 1e-9) / std::cos(std::numbers::pi / sides);
  const auto add_ring = [&](const Eigen::Vector2d& center, double ring_radius, double phase) {
    for (int k = 0; k < sides; ++k) {
      const double angle = phase + 2.0 * std::numbers::pi * k / sides;
      const Eigen::Vector2d p = center + circumscribe * ring_radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      if (point_free(p)) {
        nodes.push_back(p);
      }
    }
  };
  std::vector<Eigen::Vector2d> wall_points;
  for (const WallSegment& wall : world.wall_segments()) {
    for (const Eigen::Vector2d& end : {wall.a, wall.b}) {
      if (std::find(wall_points.begin(), wall_points.end(), end) == wall_points.end()) {
        wall_points.push_back(end);
      }
    }
  }
  for (const Eigen::Vector2d& point : wall_points) {
    add_ring(point, radius, 0.0);
  }
  for (const Obstacle& obstacle : world.obstacles) {
    if (const auto* cylinder = std::get_if<CylinderObstacle>(&obstacle)) {
      add_ring(cylinder->center, cylinder->radius + radius, 0.0);
    } else {
      const auto& box = std::get<BoxObstacle>(obstacle);
      // In phase with the box, so that ring vertices sit on the grown sides' straight parts.
      for (const Eigen::Vector2d& corner : box.footprint()) {
        add_ring(corner, radius, box.yaw);
      }
    }
  }

  // A* with the straight distance to the goal as heuristic; an edge's visibility is tested only when it
  // would shorten the way to its far node.
  constexpr std::size_t kStart = 0;
  constexpr std::size_t kGoal = 1;
  const std::size_t count = nodes.size();
  std::vector<double> cost(count, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> parent(count, count);
  std::vector<bool> settled(count, false);
  using Entry = std::pair<double, std::size_t>;  // (cost + heuristic, node)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  cost[kStart] = 0.0;
  open.emplace((to - from).norm(), kStart);
  while (!open.empty()) {
    const std::size_t u = open.top().second;
    open.pop();
    if (settled[u]) {
      continue;
    }
    settled[u] = true;
    if (u == kGoal) {
      break;
    }
    for (std::size_t v = 0; v < count; ++v) {
      if (settled[v]) {
        continue;
      }
      const double through_u = cost[u] + (nodes[v] - nodes[u]).norm();
      if (through_u < cost[v] && segment_clearance(world, nodes[u], nodes[v]) >= needed) {
        cost[v] = through_u;
        parent[v] = u;
        open.emplace(through_u + (to - nodes[v]).norm(), v);
      }
    }
  }
  if (!settled[kGoal]) {
    return std::nullopt;
  }
  FreePath path;
  path.length = cost[kGoal];
  for (std::size_t node = kGoal; node != count; node = parent[node]) {
    path.waypoints.push_back(nodes[node]);
  }
  std::reverse(path.waypoints.begin(), path.waypoints.end());
  return path;
}

std::optional<FreePath> shortest_free_path_through(const World& world, std::span<const Eigen::Vector2d> points,
                                                   double radius, const ShortestPathParams& params) {
  if (points.size() < 2) {
    throw InputError("shortest_free_path_through: needs two points or more, got " + std::to_string(points.size()));
  }
  FreePath path;
  path.waypoints.push_back(points.front());
  for (std::size_t i = 1; i < points.size(); ++i) {
    const std::optional<FreePath> leg = shortest_free_path(world, points[i - 1], points[i], radius, params);
    if (!leg) {
      return std::nullopt;
    }
    path.waypoints.insert(path.waypoints.end(), leg->waypoints.begin() + 1, leg->waypoints.end());
    path.length += leg->length;
  }
  return path;
}

}  // namespace vsnav::sim
