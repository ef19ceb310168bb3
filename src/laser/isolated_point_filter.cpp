#include "vsnav/laser/isolated_point_filter.hpp"

#include "vsnav/laser/laser_parameters.hpp"

namespace vsnav::laser {

void validate(const IsolatedPointFilterParams& params) {
  isolated_point_filter_parameters().validate(params, "laser.filter");
}

void remove_isolated_points(std::span<const ScanPoint> points, const IsolatedPointFilterParams& params,
                            std::vector<ScanPoint>& kept) {
  kept.clear();
  const double threshold_sq = params.isolated_point_threshold * params.isolated_point_threshold;
  const auto close = [&](std::size_t a, std::size_t b) {
    return (points[a].position - points[b].position).squaredNorm() <= threshold_sq;
  };
  for (std::size_t i = 0; i < points.size(); ++i) {
    const bool near_previous = i > 0 && close(i, i - 1);
    const bool near_next = i + 1 < points.size() && close(i, i + 1);
    if (near_previous || near_next) {
      kept.push_back(points[i]);
    }
  }
}

std::vector<ScanPoint> remove_isolated_points(std::span<const ScanPoint> points,
                                              const IsolatedPointFilterParams& params) {
  std::vector<ScanPoint> kept;
  remove_isolated_points(points, params, kept);
  return kept;
}

}  // namespace vsnav::laser
