#include "vsnav/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vsnav/geometry/polyline.hpp"
#include "vsnav/geometry/pose2.hpp"
#include "vsnav/sim/ray_intersection.hpp"

namespace vsnav::sim {

Eigen::Vector2d Poster::normal() const { return {std::cos(facing), std::sin(facing)}; }

Eigen::Vector2d Poster::right() const {
  // The viewer looks along −normal; its right is that direction turned clockwise by 90°.
  const Eigen::Vector2d n = normal();
  return {-n.y(), n.x()};
}

std::array<Eigen::Vector3d, 4> Poster::corners() const {
  const Eigen::Vector2d half_width = 0.5 * width * right();
  const Eigen::Vector2d middle = center.head<2>();
  const double top = center.z() + 0.5 * height;
  const double bottom = center.z() - 0.5 * height;
  const Eigen::Vector2d left_end = middle - half_width;
  const Eigen::Vector2d right_end = middle + half_width;
  return {Eigen::Vector3d(left_end.x(), left_end.y(), top), Eigen::Vector3d(right_end.x(), right_end.y(), top),
          Eigen::Vector3d(right_end.x(), right_end.y(), bottom), Eigen::Vector3d(left_end.x(), left_end.y(), bottom)};
}

std::array<Eigen::Vector2d, 4> BoxObstacle::footprint() const {
  const geometry::Pose2 world_T_box{center.x(), center.y(), yaw};
  const Eigen::Vector2d half = 0.5 * size;
  return {world_T_box * Eigen::Vector2d(-half.x(), -half.y()), world_T_box * Eigen::Vector2d(half.x(), -half.y()),
          world_T_box * Eigen::Vector2d(half.x(), half.y()), world_T_box * Eigen::Vector2d(-half.x(), half.y())};
}

double obstacle_height(const Obstacle& obstacle) {
  return std::visit([](const auto& shape) { return shape.height; }, obstacle);
}

double signed_distance_to_obstacle(const Eigen::Vector2d& point, const Obstacle& obstacle) {
  if (const auto* cylinder = std::get_if<CylinderObstacle>(&obstacle)) {
    return (point - cylinder->center).norm() - cylinder->radius;
  }
  const auto& box = std::get<BoxObstacle>(obstacle);
  // The exact signed distance to an axis-aligned rectangle, in the box frame.
  const geometry::Pose2 world_T_box{box.center.x(), box.center.y(), box.yaw};
  const Eigen::Vector2d local = world_T_box.inverse() * point;
  const Eigen::Vector2d q = local.cwiseAbs() - 0.5 * box.size;
  return q.cwiseMax(0.0).norm() + std::min(std::max(q.x(), q.y()), 0.0);
}

bool segment_crosses_obstacle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Obstacle& obstacle) {
  const auto interval = intersect_ray_obstacle(a, b - a, obstacle);
  return interval && interval->t_enter <= 1.0 && interval->t_exit >= 0.0;
}

double segment_obstacle_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Obstacle& obstacle) {
  if (segment_crosses_obstacle(a, b, obstacle)) {
    return 0.0;
  }
  if (const auto* cylinder = std::get_if<CylinderObstacle>(&obstacle)) {
    return std::max(0.0, geometry::point_segment_distance(cylinder->center, a, b) - cylinder->radius);
  }
  // Segment and rectangle apart: the closest pair has a corner of one or an end of the other.
  double distance = std::min(signed_distance_to_obstacle(a, obstacle), signed_distance_to_obstacle(b, obstacle));
  for (const Eigen::Vector2d& corner : std::get<BoxObstacle>(obstacle).footprint()) {
    distance = std::min(distance, geometry::point_segment_distance(corner, a, b));
  }
  return distance;
}

std::vector<WallSegment> World::wall_segments() const {
  std::vector<WallSegment> segments;
  for (const auto& polyline : walls) {
    for (std::size_t i = 1; i < polyline.size(); ++i) {
      if (polyline[i] != polyline[i - 1]) {
        segments.push_back({polyline[i - 1], polyline[i]});
      }
    }
  }
  return segments;
}

const Poster* World::find_poster(const std::string& id) const {
  const auto found = std::find_if(posters.begin(), posters.end(), [&](const Poster& p) { return p.id == id; });
  return found == posters.end() ? nullptr : &*found;
}

std::vector<CylinderObstacle> World::people_at(double t) const {
  std::vector<CylinderObstacle> cylinders;
  for (const Walker& walker : people) {
    cylinders.push_back({walker_state(walker, t).position, walker.radius, walker.height});
  }
  return cylinders;
}

World World::with_people_standing(const std::vector<CylinderObstacle>& standing) const {
  World frozen = *this;
  for (const CylinderObstacle& person : standing) {
    frozen.obstacles.emplace_back(person);
  }
  frozen.people.clear();
  return frozen;
}

double distance_to_nearest_surface(const World& world, const Eigen::Vector2d& point) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const WallSegment& wall : world.wall_segments()) {
    nearest = std::min(nearest, geometry::point_segment_distance(point, wall.a, wall.b));
  }
  for (const Obstacle& obstacle : world.obstacles) {
    nearest = std::min(nearest, signed_distance_to_obstacle(point, obstacle));
  }
  return nearest;
}

bool line_of_sight_blocked(const World& world, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  // Ends that touch a surface (a poster corner on its wall) must not count as blocked: shrink the segment.
  constexpr double kEndMargin = 1e-6;
  const Eigen::Vector2d a = from.head<2>();
  const Eigen::Vector2d direction = to.head<2>() - a;
  const auto height_at = [&](double t) { return from.z() + t * (to.z() - from.z()); };
  for (const WallSegment& wall : world.wall_segments()) {
    const auto hit = intersect_ray_segment(a, direction, wall.a, wall.b);
    if (hit && hit->t > kEndMargin && hit->t < 1.0 - kEndMargin && height_at(hit->t) < world.wall_height) {
      return true;
    }
  }
  for (const Obstacle& obstacle : world.obstacles) {
    const auto interval = intersect_ray_obstacle(a, direction, obstacle);
    if (!interval) {
      continue;
    }
    const double t0 = std::max(interval->t_enter, kEndMargin);
    const double t1 = std::min(interval->t_exit, 1.0 - kEndMargin);
    // The height is linear in t, so its lowest value over the overlap is at one end of it.
    if (t0 < t1 && std::min(height_at(t0), height_at(t1)) < obstacle_height(obstacle)) {
      return true;
    }
  }
  return false;
}

}  // namespace vsnav::sim
