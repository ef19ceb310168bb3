#include "vsnav/navigation/narrow_passage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

namespace vsnav::navigation {

namespace {

// cos 30°: the cone round the outward normal in which the other side of the passage is looked for.
constexpr double kAcrossCosine = 0.8660254037844387;

// [m] the nearest of `points` to `robot` within the cone round `normal`; +inf when none.
double nearest_across(const Eigen::Vector2d& robot, const Eigen::Vector2d& normal,
                      std::span<const Eigen::Vector2d> points) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& point : points) {
    const Eigen::Vector2d offset = point - robot;
    const double distance = offset.norm();
    if (distance < nearest && offset.dot(normal) >= kAcrossCosine * distance) {
      nearest = distance;
    }
  }
  return nearest;
}

}  // namespace

std::optional<double> passage_half_width(const Eigen::Vector2d& robot, const Eigen::Vector2d& closest_point,
                                         const laser::PointGroups& clusters, std::size_t avoided,
                                         const laser::PointGroups* remembered, double d0) {
  const Eigen::Vector2d from_boundary = robot - closest_point;
  const double to_boundary = from_boundary.norm();
  if (!(to_boundary > 1e-9)) {
    return std::nullopt;  // on the boundary: no normal
  }
  const Eigen::Vector2d normal = from_boundary / to_boundary;
  double across = std::numeric_limits<double>::infinity();
  for (std::size_t group = 0; group < clusters.size(); ++group) {
    if (group != avoided) {
      across = std::min(across, nearest_across(robot, normal, clusters[group]));
    }
  }
  if (remembered) {
    across = std::min(across, nearest_across(robot, normal, remembered->all_points()));
  }
  const double width = to_boundary + across;
  if (!(width < 2.0 * d0)) {
    return std::nullopt;
  }
  return 0.5 * width;
}

}  // namespace vsnav::navigation
