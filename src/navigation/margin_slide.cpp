#include "vsnav/navigation/margin_slide.hpp"

#include <cmath>

#include "vsnav/geometry/angle.hpp"
#include "vsnav/navigation/clearance_margin.hpp"

namespace vsnav::navigation {

std::optional<double> margin_slide_angular(const geometry::Pose2& robot, const Eigen::Vector2d& nearest_point,
                                           double way_round_angle, double law_angular,
                                           const MarginSlideParams& params) {
  const Eigen::Vector2d to_point = nearest_point - robot.translation();
  const Eigen::Vector2d heading(std::cos(robot.theta), std::sin(robot.theta));
  if (params.band <= 0.0 || to_point.norm() >= params.margin + params.band || to_point.dot(heading) <= 0.0 ||
      std::abs(geometry::angle_difference(robot.theta, way_round_angle)) >= params.max_heading_error) {
    return std::nullopt;
  }
  const double point_side = heading.x() * to_point.y() - heading.y() * to_point.x();  // > 0: the point on the left
  if (point_side * law_angular <= 0.0) {
    return std::nullopt;  // the law already turns away from the point
  }
  const double turn = turn_along_point(to_point, robot.theta);
  if (std::cos(robot.theta + turn - way_round_angle) <= 0.0) {
    return std::nullopt;  // sliding along the point would go back against the way round
  }
  return params.gain * turn;
}

}  // namespace vsnav::navigation
