#pragma once

// The shortest collision-free path of a circular robot through the world, the yardstick of a mission's path
// length (`path_length_ratio` in `vsnav batch`). Ground truth about the world, never an input of the robot's
// software.
//
// Method: a visibility graph. The free space of a disc of radius r is the floor minus every wall and obstacle
// grown by r; its shortest paths are straight segments joined by arcs of radius r round convex corners (and of
// radius R + r round cylinders). Each such arc is replaced by a polygon of `corner_sides` sides circumscribed
// about it, whose vertices become the graph's nodes with the start and the goal; two nodes are joined when the
// straight segment between them keeps a clearance of at least r from every wall and obstacle, tested against
// the exact shapes. The path found is therefore collision-free for the true radius, and at most the polygon's
// excess perimeter (0.32 % of the arcs for 32 sides) longer than the exact shortest path. A grid search would
// be both longer (its headings are quantised) and not exactly collision-free; the worlds here hold a few
// dozen corners, so the graph is small.

#include <Eigen/Core>
#include <optional>
#include <span>
#include <vector>

#include "vsnav/sim/world.hpp"

namespace vsnav::sim {

struct ShortestPathParams {
  int corner_sides = 32;  //!< [1] sides of the polygon that stands for a full circle round a corner, in [8, 1024]

  /// Throws ConfigError naming the field when it is out of its range.
  void validate() const;
};

/// A collision-free polyline from start to goal.
struct FreePath {
  std::vector<Eigen::Vector2d> waypoints;  //!< [m] start first, goal last
  double length = 0.0;                     //!< [m] sum of the segment lengths
};

/// Clearance [m] of a straight move of the robot's centre from `a` to `b`: the least distance from the segment
/// to any wall or obstacle footprint (0 when it crosses one). Subtract the robot's radius for the gap.
double segment_clearance(const World& world, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

/// The shortest path for a disc of `radius` [m] from `from` to `to`, or nothing when there is none (a start
/// or goal closer than `radius` to a surface, or no way through). Throws InputError for a radius that is not
/// finite and > 0 or a non-finite point, ConfigError for bad params.
std::optional<FreePath> shortest_free_path(const World& world, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                           double radius, const ShortestPathParams& params = {});

/// The shortest path for a disc of `radius` [m] through `points` in their order (a route's key views): the
/// shortest paths between consecutive points joined; nothing when one of them has none. Throws InputError for
/// fewer than two points, and as shortest_free_path.
std::optional<FreePath> shortest_free_path_through(const World& world, std::span<const Eigen::Vector2d> points,
                                                   double radius, const ShortestPathParams& params = {});

}  // namespace vsnav::sim
