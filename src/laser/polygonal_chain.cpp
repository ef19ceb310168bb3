#include "vsnav/laser/polygonal_chain.hpp"

#include <cmath>
#include <utility>

#include "chain_split.hpp"
#include "vsnav/laser/laser_parameters.hpp"

namespace vsnav::laser {

namespace {

// Distance [m] of p from the line through a and b, or from a when they coincide.
double line_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d chord = b - a;
  const double length = chord.norm();
  const Eigen::Vector2d offset = p - a;
  if (length == 0.0) {
    return offset.norm();
  }
  return std::abs(chord.x() * offset.y() - chord.y() * offset.x()) / length;
}

// The farthest point strictly between first and last from their chord, and its distance (0 if none).
std::pair<std::size_t, double> farthest_from_chord(std::span<const Eigen::Vector2d> points, std::size_t first,
                                                    std::size_t last) {
  std::size_t farthest = first;
  double distance = 0.0;
  for (std::size_t k = first + 1; k < last; ++k) {
    const double d = line_distance(points[k], points[first], points[last]);
    if (d > distance) {
      distance = d;
      farthest = k;
    }
  }
  return {farthest, distance};
}

// Appends, in order, the split vertices strictly between first and last. The recursion depth is bounded by
// the number of points (a few hundred per cluster), and it allocates nothing beyond `vertices`.
void split(std::span<const Eigen::Vector2d> points, std::size_t first, std::size_t last, double threshold,
           std::vector<std::size_t>& vertices) {
  if (last <= first + 1) {
    return;
  }
  const auto [farthest, distance] = farthest_from_chord(points, first, last);
  if (distance <= threshold) {
    return;
  }
  split(points, first, farthest, threshold, vertices);
  vertices.push_back(farthest);
  split(points, farthest, last, threshold, vertices);
}

struct Line {
  Eigen::Vector2d point;      // a point of the line (the centroid of the fitted points)
  Eigen::Vector2d direction;  // unit
};

// Total least squares line through points[first..last]: the centroid and the principal axis of the scatter.
Line fit_line(std::span<const Eigen::Vector2d> points, std::size_t first, std::size_t last) {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (std::size_t k = first; k <= last; ++k) {
    centroid += points[k];
  }
  centroid /= static_cast<double>(last - first + 1);
  double sxx = 0.0;
  double sxy = 0.0;
  double syy = 0.0;
  for (std::size_t k = first; k <= last; ++k) {
    const Eigen::Vector2d d = points[k] - centroid;
    sxx += d.x() * d.x();
    sxy += d.x() * d.y();
    syy += d.y() * d.y();
  }
  const double angle = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  return {centroid, {std::cos(angle), std::sin(angle)}};
}

Eigen::Vector2d project_on(const Line& line, const Eigen::Vector2d& p) {
  return line.point + line.direction.dot(p - line.point) * line.direction;
}

// Where two fitted lines meet; near-parallel lines (a straight run split only by noise) meet at the mean of
// the original vertex's projections on both, which stays on the data.
Eigen::Vector2d intersect(const Line& a, const Line& b, const Eigen::Vector2d& original_vertex) {
  const double cross = a.direction.x() * b.direction.y() - a.direction.y() * b.direction.x();
  if (std::abs(cross) < 1e-3) {  // < 0.06°
    return 0.5 * (project_on(a, original_vertex) + project_on(b, original_vertex));
  }
  const Eigen::Vector2d offset = b.point - a.point;
  const double s = (offset.x() * b.direction.y() - offset.y() * b.direction.x()) / cross;
  return a.point + s * a.direction;
}

}  // namespace

void validate(const PolygonalChainParams& params) {
  polygonal_chain_parameters().validate(params, "laser.polygonal_chain");
}

void split_and_merge(std::span<const Eigen::Vector2d> points, double split_threshold,
                     std::vector<std::size_t>& vertex_indices) {
  detail::split_chain(points, vertex_indices, [&](std::size_t first, std::size_t last, std::vector<std::size_t>& out) {
    split(points, first, last, split_threshold, out);
  });
  if (vertex_indices.size() < 3) {
    return;
  }
  // Merge: a vertex goes when the chord between its kept predecessor and its successor fits every point
  // between them (a split forced early by a far outlier can leave such a vertex).
  std::size_t kept = 0;
  for (std::size_t r = 1; r + 1 < vertex_indices.size(); ++r) {
    const std::size_t from = vertex_indices[kept];
    const std::size_t to = vertex_indices[r + 1];
    if (farthest_from_chord(points, from, to).second > split_threshold) {
      vertex_indices[++kept] = vertex_indices[r];
    }
  }
  vertex_indices[++kept] = vertex_indices.back();
  vertex_indices.resize(kept + 1);
}

void polygonal_chain(std::span<const Eigen::Vector2d> points, const PolygonalChainParams& params,
                     PolygonalChain& chain) {
  split_and_merge(points, params.split_threshold, chain.vertex_indices);
  const std::vector<std::size_t>& v = chain.vertex_indices;
  chain.vertices.clear();
  if (!params.least_squares_refinement || v.size() < 2) {
    for (const std::size_t index : v) {
      chain.vertices.push_back(points[index]);
    }
    return;
  }
  Line previous = fit_line(points, v[0], v[1]);
  chain.vertices.push_back(project_on(previous, points[v[0]]));
  for (std::size_t j = 1; j + 1 < v.size(); ++j) {
    const Line next = fit_line(points, v[j], v[j + 1]);
    chain.vertices.push_back(intersect(previous, next, points[v[j]]));
    previous = next;
  }
  chain.vertices.push_back(project_on(previous, points[v.back()]));
}

PolygonalChain polygonal_chain(std::span<const Eigen::Vector2d> points, const PolygonalChainParams& params) {
  PolygonalChain chain;
  polygonal_chain(points, params, chain);
  return chain;
}

}  // namespace vsnav::laser
