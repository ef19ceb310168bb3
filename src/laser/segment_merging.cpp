#include "vsnav/laser/segment_merging.hpp"

#include "parameter_checks.hpp"

namespace vsnav::laser {

void validate(const MergeParams& params) {
  detail::require_positive(params.small_gap_max_angle, "laser.merge.small_gap_max_angle", "rad");
  detail::require_positive(params.small_gap_distance, "laser.merge.small_gap_distance", "m");
  detail::require_positive(params.large_gap_distance, "laser.merge.large_gap_distance", "m");
}

void merge_segments(std::span<const ScanPoint> points, std::span<const IndexRange> segments,
                    const MergeParams& params, PointGroups& clusters) {
  clusters.clear();
  const IndexRange* previous = nullptr;
  for (const IndexRange& segment : segments) {
    if (segment.empty()) {
      continue;
    }
    if (previous != nullptr) {
      const ScanPoint& last = points[previous->end - 1];
      const ScanPoint& first = points[segment.begin];
      const double gap = first.angle - last.angle;  // > 0: beams sweep counter-clockwise
      const double threshold =
          gap <= params.small_gap_max_angle ? params.small_gap_distance : params.large_gap_distance;
      if ((first.position - last.position).norm() > threshold) {
        clusters.close_group();  // the segment starts a new cluster
      }
    }
    for (std::size_t i = segment.begin; i < segment.end; ++i) {
      clusters.add_point(points[i].position);
    }
    previous = &segment;
  }
  if (previous != nullptr) {
    clusters.close_group();
  }
}

PointGroups merge_segments(std::span<const ScanPoint> points, std::span<const IndexRange> segments,
                           const MergeParams& params) {
  PointGroups clusters;
  merge_segments(points, segments, params, clusters);
  return clusters;
}

}  // namespace vsnav::laser
