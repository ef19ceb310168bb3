#include "vsnav/control/obstacle_envelope.hpp"

#include <algorithm>
#include <cmath>

#include "vsnav/control/control_parameters.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::control {

void validate(const AvoidanceEnvelopes& envelopes, const std::string& key_path) {
  avoidance_envelope_parameters().validate(envelopes, key_path);
}

geometry::PathError reversed(const geometry::PathError& error) {
  return {-error.lateral_distance, geometry::wrap_angle(error.heading_error + geometry::pi), -error.curvature};
}

namespace {

// +1 when the robot travels with the boundary on its right (clockwise), −1 otherwise.
double side_sign(Circumnavigation direction) { return direction == Circumnavigation::clockwise ? 1.0 : -1.0; }

}  // namespace

geometry::PathError boundary_error_along(const geometry::PathError& boundary_error, Circumnavigation direction) {
  // Clockwise travel keeps the obstacle on the right, i.e. the robot on the left of its direction of travel.
  const bool robot_left_of_parameter_direction = boundary_error.lateral_distance >= 0.0;
  const bool travel_with_parameter = robot_left_of_parameter_direction == (direction == Circumnavigation::clockwise);
  return travel_with_parameter ? boundary_error : reversed(boundary_error);
}

geometry::PathError envelope_error(const geometry::PathError& boundary_along, Circumnavigation direction, double d0) {
  const double side = side_sign(direction);
  const double offset = side * d0;  // ξ₀ lies on the robot's side, at signed distance `offset` (left > 0)
  constexpr double max_curvature = 100.0;  // [1/m] a 1 cm radius: the cusp of an envelope tighter than d0
  const double denominator = 1.0 - offset * boundary_along.curvature;
  double curvature = 0.0;
  if (denominator > 1.0 / max_curvature * std::abs(boundary_along.curvature)) {
    curvature = boundary_along.curvature / denominator;  // eq. 2.10c
  } else {
    curvature = std::copysign(max_curvature, boundary_along.curvature);
  }
  return {boundary_along.lateral_distance - offset,  // eq. 2.10a
          boundary_along.heading_error,              // eq. 2.10b
          curvature};
}

Circumnavigation choose_circumnavigation(double boundary_tangent_angle, double boundary_lateral_distance,
                                         const Eigen::Vector2d& goal_direction, double robot_heading,
                                         Circumnavigation on_tie, double head_on_tolerance) {
  const Eigen::Vector2d tangent(std::cos(boundary_tangent_angle), std::sin(boundary_tangent_angle));
  const double goal_norm = goal_direction.norm();
  double along = goal_norm > 0.0 ? tangent.dot(goal_direction) / goal_norm : 0.0;
  if (std::abs(along) < head_on_tolerance) {
    along = tangent.dot(Eigen::Vector2d(std::cos(robot_heading), std::sin(robot_heading)));
  }
  if (std::abs(along) < head_on_tolerance) {
    return on_tie;
  }
  // Travelling with the parameter direction keeps the obstacle on the right (clockwise) when the robot is
  // left of that direction.
  const bool with_parameter = along > 0.0;
  const bool robot_left = boundary_lateral_distance >= 0.0;
  return with_parameter == robot_left ? Circumnavigation::clockwise : Circumnavigation::counter_clockwise;
}

}  // namespace vsnav::control
