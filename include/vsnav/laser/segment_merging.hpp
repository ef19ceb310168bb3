#pragma once

// THESIS §4 step 3: merging of adjacent segments that noise or occlusion split apart.

#include <span>
#include <vector>

#include "vsnav/laser/laser_scan.hpp"
#include "vsnav/laser/point_groups.hpp"

namespace vsnav::laser {

/// The angular-gap rule of THESIS §4 step 3. The gap between two segments is the angle between the last
/// beam of one and the first beam of the next as seen from the laser. A small gap (a few beams lost to
/// noise, a thin occluder, a depth step) allows a large distance between their nearest end points; a large
/// gap (free space between two objects) allows only a small one, so that objects a robot could pass
/// between stay apart.
struct MergeParams {
  double small_gap_max_angle = 0.05;   //!< [rad] gaps up to this (≈ 2.9°, 8 URG-04LX beams) are small, > 0
  double small_gap_distance = 0.6;     //!< [m] merge distance across a small gap, > 0
  double large_gap_distance = 0.2;     //!< [m] merge distance across a large gap, > 0
};

/// Throws ConfigError (key `laser.merge.<name>`) for a value out of its range.
void validate(const MergeParams& params);

/// Walks the segments in beam order and appends each to the cluster being built when the distance from
/// that cluster's last point to the segment's first point is within the threshold the angular gap selects;
/// otherwise the segment starts a new cluster. Clusters hold the segments' points (positions) in beam
/// order; the points of discarded segments between merged ones are not part of a cluster. The last and the
/// first cluster are joined by the same rule across the seam of the sweep (the gap closing the turn), so that
/// an object behind a full-turn scanner is one cluster, ordered from the last beams round to the first.
/// Replaces the contents of `clusters`, reusing its capacity.
void merge_segments(std::span<const ScanPoint> points, std::span<const IndexRange> segments,
                    const MergeParams& params, PointGroups& clusters);

/// The same, returned by value.
PointGroups merge_segments(std::span<const ScanPoint> points, std::span<const IndexRange> segments,
                           const MergeParams& params = {});

}  // namespace vsnav::laser
