#pragma once

// Exact intersections of a floor-plane ray p(t) = origin + t·direction (t ≥ 0) with the shapes of the
// world's floor plan. They serve the laser ray caster, the camera renderer and the scene checks. With a
// unit direction t is a distance [m]; with any other direction it is in units of ‖direction‖.

#include <Eigen/Core>
#include <optional>

#include "vsnav/sim/world.hpp"

namespace vsnav::sim {

/// Where a ray crosses a shape: it enters at `t_enter` and leaves at `t_exit` (t_enter ≤ t_exit), through a
/// side with outward unit normal `enter_normal`. A ray starting inside a shape has t_enter < 0.
struct RayInterval {
  double t_enter = 0.0;                                  //!< ray parameter where it enters
  double t_exit = 0.0;                                   //!< ray parameter where it leaves
  Eigen::Vector2d enter_normal = Eigen::Vector2d::Zero();  //!< outward normal of the entry side
};

/// The ray parameter t ≥ 0 where the ray meets the segment [a, b], and the position s ∈ [0, 1] along the
/// segment (a + s (b − a)); nothing when it misses or runs parallel to it.
struct SegmentHit {
  double t = 0.0;  //!< ray parameter of the hit
  double s = 0.0;  //!< [1] position along the segment, 0 at a, 1 at b
};
std::optional<SegmentHit> intersect_ray_segment(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                                                const Eigen::Vector2d& a, const Eigen::Vector2d& b);

/// The same for the ray's whole line and the whole line through a and b: t and s of any sign; nothing when the
/// lines are parallel.
std::optional<SegmentHit> intersect_lines(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                                          const Eigen::Vector2d& a, const Eigen::Vector2d& b);

/// The stretch of the ray's line inside a box footprint (slab method), or nothing when the line misses it
/// or the box lies entirely behind the origin (t_exit < 0).
std::optional<RayInterval> intersect_ray_box(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                                             const BoxObstacle& box);

/// The stretch of the ray's line inside a circle, or nothing when it misses it or the circle lies behind.
std::optional<RayInterval> intersect_ray_circle(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                                                const Eigen::Vector2d& center, double radius);

/// Either obstacle kind.
std::optional<RayInterval> intersect_ray_obstacle(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                                                  const Obstacle& obstacle);

}  // namespace vsnav::sim
