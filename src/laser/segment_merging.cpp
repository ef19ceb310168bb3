#include "vsnav/laser/segment_merging.hpp"

#include "vsnav/geometry/angle.hpp"
#include "vsnav/laser/laser_parameters.hpp"

namespace vsnav::laser {

void validate(const MergeParams& params) {
  merge_parameters().validate(params, "laser.merge");
}

void merge_segments(std::span<const ScanPoint> points, std::span<const IndexRange> segments,
                    const MergeParams& params, PointGroups& clusters) {
  clusters.clear();
  const auto joins = [&](const ScanPoint& last, const ScanPoint& first, double gap) {
    const double threshold = gap <= params.small_gap_max_angle ? params.small_gap_distance : params.large_gap_distance;
    return (first.position - last.position).norm() <= threshold;
  };
  const IndexRange* first_segment = nullptr;
  const IndexRange* previous = nullptr;
  for (const IndexRange& segment : segments) {
    if (segment.empty()) {
      continue;
    }
    if (previous != nullptr) {
      const ScanPoint& last = points[previous->end - 1];
      const ScanPoint& first = points[segment.begin];
      if (!joins(last, first, first.angle - last.angle)) {  // gap > 0: beams sweep counter-clockwise
        clusters.close_group();  // the segment starts a new cluster
      }
    } else {
      first_segment = &segment;
    }
    for (std::size_t i = segment.begin; i < segment.end; ++i) {
      clusters.add_point(points[i].position);
    }
    previous = &segment;
  }
  if (previous == nullptr) {
    return;
  }
  clusters.close_group();
  // Across the seam, from the last beam round to the first: the same rule with the gap that closes the turn.
  // It matters for a full-turn scanner; a 240° one leaves a 120° gap, which joins only points within the
  // large-gap distance of each other, within about 0.1 m of the laser.
  const ScanPoint& last = points[previous->end - 1];
  const ScanPoint& first = points[first_segment->begin];
  if (clusters.size() >= 2 && joins(last, first, first.angle + 2.0 * geometry::pi - last.angle)) {
    clusters.join_last_to_first();
  }
}

PointGroups merge_segments(std::span<const ScanPoint> points, std::span<const IndexRange> segments,
                           const MergeParams& params) {
  PointGroups clusters;
  merge_segments(points, segments, params, clusters);
  return clusters;
}

}  // namespace vsnav::laser
