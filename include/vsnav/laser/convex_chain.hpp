#pragma once

// THESIS §4 step 6: the convex polygonal chain of a cluster, which has no vertex concave as seen from the
// sensor, so that a robot going round it is never drawn into a concave part of the obstacle.

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

namespace vsnav::laser {

struct ConvexChainParams {
  double split_threshold = 0.05;  //!< thr_p [m] of step 6: a point this far in front of a chord becomes a vertex, > 0
};

/// Throws ConfigError (key `laser.convex_chain.<name>`) for a value out of its range.
void validate(const ConvexChainParams& params);

/// Split-and-merge keeping only split points on the sensor's side of the chord (the sign of the triangle
/// area of eq. 2.4 compared with the viewpoint's): start from the chord between the first and last point;
/// split a chord at the point farthest in front of it (towards `viewpoint`) while that distance exceeds
/// the threshold. Each vertex so added bulges towards the viewpoint, so every turn of the chain is convex
/// as seen from it, and every point of the cluster lies behind the chain or less than the threshold in
/// front of it. `points` must be ordered counter-clockwise about `viewpoint` (beam order of a scan).
/// Writes vertex indices, first and last point included. Reuses the capacity of `vertex_indices`.
void convex_chain(std::span<const Eigen::Vector2d> points, const Eigen::Vector2d& viewpoint,
                  const ConvexChainParams& params, std::vector<std::size_t>& vertex_indices);

/// The same, returned by value.
std::vector<std::size_t> convex_chain(std::span<const Eigen::Vector2d> points, const Eigen::Vector2d& viewpoint,
                                      const ConvexChainParams& params = {});

}  // namespace vsnav::laser
