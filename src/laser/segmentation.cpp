#include "vsnav/laser/segmentation.hpp"

#include <string>

#include "vsnav/laser/laser_parameters.hpp"

namespace vsnav::laser {

void validate(const SegmentationParams& params) {
  segmentation_parameters().validate(params, "laser.segmentation");
}

void segment_scan(std::span<const ScanPoint> points, const SegmentationParams& params,
                  std::vector<IndexRange>& segments) {
  segments.clear();
  const double break_sq = params.break_distance * params.break_distance;
  std::size_t begin = 0;
  for (std::size_t i = 1; i <= points.size(); ++i) {
    const bool ends_here =
        i == points.size() || (points[i].position - points[i - 1].position).squaredNorm() > break_sq;
    if (!ends_here) {
      continue;
    }
    if (i - begin >= params.min_points) {
      segments.push_back({begin, i});
    }
    begin = i;
  }
}

std::vector<IndexRange> segment_scan(std::span<const ScanPoint> points, const SegmentationParams& params) {
  std::vector<IndexRange> segments;
  segment_scan(points, params, segments);
  return segments;
}

}  // namespace vsnav::laser
