#pragma once

#include <Eigen/Core>
#include <span>

namespace vsnav::geometry {

/// The 2-D cross product u × v = u_x v_y − u_y v_x: > 0 when v points to the left of u (inline: renderer and
/// ray caster call it per ray and edge).
inline double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); }

/// a = ½ det [[x₀, x₁, x₂], [y₀, y₁, y₂], [1, 1, 1]] [m²] (THESIS §4, step 6): > 0 when p0 → p1 → p2 turns
/// counter-clockwise, < 0 clockwise, 0 for collinear points.
double signed_triangle_area(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& p2);

/// The point of segment [a, b] closest to p (a itself when the segment has zero length).
Eigen::Vector2d closest_point_on_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

/// Euclidean distance [m] from p to the segment [a, b].
double point_segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

/// Sum of the segment lengths [m] of an open polyline (0 for fewer than two points).
double polyline_length(std::span<const Eigen::Vector2d> points);

}  // namespace vsnav::geometry
