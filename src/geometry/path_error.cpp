#include "vsnav/geometry/path_error.hpp"

#include <cmath>

#include "input_checks.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::geometry {

PathError path_error(const CurveProjection& projection, double robot_heading) {
  return {projection.signed_distance, angle_difference(robot_heading, projection.tangent_angle),
          projection.curvature};
}

CurveProjection project_on_line(const Eigen::Vector2d& query, const Eigen::Vector2d& point,
                                const Eigen::Vector2d& direction) {
  detail::require_finite(query, "query point");
  detail::require_finite(point, "line point");
  detail::require_finite(direction, "line direction");
  const double length = direction.norm();
  if (length == 0.0) {
    throw InputError("line direction is the zero vector; give a direction");
  }
  const Eigen::Vector2d unit = direction / length;
  const Eigen::Vector2d offset = query - point;
  const double along = unit.dot(offset);
  const double across = unit.x() * offset.y() - unit.y() * offset.x();
  return {along, point + along * unit, across, std::atan2(unit.y(), unit.x()), 0.0};
}

}  // namespace vsnav::geometry
