#pragma once

// Private to the laser module: the frame shared by the two split-and-merge chains (steps 5 and 6).

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

namespace vsnav::laser::detail {

/// Writes the chain's vertex indices into `vertex_indices`: the first point, what `split_between(first, last,
/// vertex_indices)` appends between the first and last point, and the last point (one index for one point,
/// none for none).
template <typename SplitBetween>
void split_chain(std::span<const Eigen::Vector2d> points, std::vector<std::size_t>& vertex_indices,
                 SplitBetween&& split_between) {
  vertex_indices.clear();
  if (points.empty()) {
    return;
  }
  vertex_indices.push_back(0);
  if (points.size() == 1) {
    return;
  }
  split_between(std::size_t{0}, points.size() - 1, vertex_indices);
  vertex_indices.push_back(points.size() - 1);
}

}  // namespace vsnav::laser::detail
