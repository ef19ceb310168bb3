#pragma once

// THESIS §4 step 5: the polygonal chain of a cluster by split-and-merge (Ramer, Douglas–Peucker), with the
// optional least-squares refinement of each segment.

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

namespace vsnav::laser {

struct PolygonalChainParams {
  /// thr_p [m]: a chord is split at its farthest point while that point is farther than this, > 0. The
  /// thesis leaves it open; 0.05 m is above the URG-04LX's range noise (±10 mm to 1 m, 1 % beyond) out to
  /// 3 m, so vertices come from shape, not noise, where the robot reacts to obstacles.
  double split_threshold = 0.05;
  /// Fit a line to the points of each segment by total least squares and place the vertices where
  /// consecutive lines meet (the "refinement" of THESIS §4 step 5); off: vertices are cluster points.
  bool least_squares_refinement = false;
};

/// Throws ConfigError (key `laser.polygonal_chain.<name>`) for a value out of its range.
void validate(const PolygonalChainParams& params);

/// A cluster's polygonal chain.
struct PolygonalChain {
  std::vector<std::size_t> vertex_indices;  //!< the cluster points where the chain breaks, first and last included
  std::vector<Eigen::Vector2d> vertices;    //!< [m] the chain's vertices (the indexed points, or refined ones)
};

/// Split-and-merge of the ordered points: split every chord at its farthest point while that point is
/// farther than `split_threshold` [m] from the chord's line, then drop each vertex whose two neighbours'
/// chord stays within the threshold of every point between them. Writes the indices of the vertices,
/// first and last point included (one index for a single point, none for no points). Replaces the contents
/// of `vertex_indices`, reusing its capacity.
void split_and_merge(std::span<const Eigen::Vector2d> points, double split_threshold,
                     std::vector<std::size_t>& vertex_indices);

/// The polygonal chain of an ordered cluster (THESIS §4 step 5). Reuses the capacity of `chain`.
void polygonal_chain(std::span<const Eigen::Vector2d> points, const PolygonalChainParams& params,
                     PolygonalChain& chain);

/// The same, returned by value.
PolygonalChain polygonal_chain(std::span<const Eigen::Vector2d> points, const PolygonalChainParams& params = {});

}  // namespace vsnav::laser
