#include "vsnav/laser/convex_chain.hpp"

#include "chain_split.hpp"
#include "vsnav/geometry/polyline.hpp"
#include "vsnav/laser/laser_parameters.hpp"

namespace vsnav::laser {

namespace {

// Appends, in order, the convex vertices strictly between first and last.
void split_convex(std::span<const Eigen::Vector2d> points, const Eigen::Vector2d& viewpoint, std::size_t first,
                  std::size_t last, double threshold, std::vector<std::size_t>& vertices) {
  if (last <= first + 1) {
    return;
  }
  const Eigen::Vector2d& a = points[first];
  const Eigen::Vector2d chord = points[last] - a;
  const double length = chord.norm();
  if (length == 0.0) {
    return;  // a cluster that closes on itself: no side to call the front
  }
  // Eq. 2.4's sign test: the front is the viewpoint's side of the chord (its left for a chord spanning less
  // than half a turn of a counter-clockwise scan, which is also the choice when the viewpoint is on the line).
  const double front = geometry::cross(chord, viewpoint - a) < 0.0 ? -1.0 : 1.0;
  std::size_t farthest = first;
  double distance = threshold;
  for (std::size_t k = first + 1; k < last; ++k) {
    const double d = front * geometry::cross(chord, points[k] - a) / length;
    if (d > distance) {
      distance = d;
      farthest = k;
    }
  }
  if (farthest == first) {
    return;  // nothing farther than the threshold in front: every point is behind or near the chord
  }
  split_convex(points, viewpoint, first, farthest, threshold, vertices);
  vertices.push_back(farthest);
  split_convex(points, viewpoint, farthest, last, threshold, vertices);
}

}  // namespace

void validate(const ConvexChainParams& params) {
  convex_chain_parameters().validate(params, "laser.convex_chain");
}

void convex_chain(std::span<const Eigen::Vector2d> points, const Eigen::Vector2d& viewpoint,
                  const ConvexChainParams& params, std::vector<std::size_t>& vertex_indices) {
  detail::split_chain(points, vertex_indices, [&](std::size_t first, std::size_t last, std::vector<std::size_t>& out) {
    split_convex(points, viewpoint, first, last, params.split_threshold, out);
  });
}

std::vector<std::size_t> convex_chain(std::span<const Eigen::Vector2d> points, const Eigen::Vector2d& viewpoint,
                                      const ConvexChainParams& params) {
  std::vector<std::size_t> vertex_indices;
  convex_chain(points, viewpoint, params, vertex_indices);
  return vertex_indices;
}

}  // namespace vsnav::laser
