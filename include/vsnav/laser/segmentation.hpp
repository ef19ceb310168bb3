#pragma once

// THESIS §4 step 2: Successive Edge Following segmentation.

#include <cstddef>
#include <span>
#include <vector>

#include "vsnav/laser/laser_scan.hpp"
#include "vsnav/laser/point_groups.hpp"

namespace vsnav::laser {

struct SegmentationParams {
  double break_distance = 0.2;  //!< [m] a new segment starts where adjacent points are farther apart, > 0
  std::size_t min_points = 3;   //!< segments with fewer points are discarded, ≥ 1
};

/// Throws ConfigError (key `laser.segmentation.<name>`) for a value out of its range.
void validate(const SegmentationParams& params);

/// Cuts `points` (filtered returns in beam order) where the distance between adjacent points exceeds
/// break_distance and keeps the pieces of at least min_points points, as index ranges into `points` in
/// beam order. Replaces the contents of `segments`, reusing its capacity.
void segment_scan(std::span<const ScanPoint> points, const SegmentationParams& params,
                  std::vector<IndexRange>& segments);

/// The same, returned by value.
std::vector<IndexRange> segment_scan(std::span<const ScanPoint> points, const SegmentationParams& params = {});

}  // namespace vsnav::laser
