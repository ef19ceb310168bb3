#include "vsnav/control/potential_field.hpp"

#include <cmath>

#include "vsnav/control/control_parameters.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/parameter_checks.hpp"

namespace vsnav::control {

void validate(const PotentialFieldGains& gains, const std::string& key_path) {
  potential_field_parameters().validate(gains, key_path);
}

namespace {

void require_positive_distance(double obstacle_distance) {
  require_finite_argument(obstacle_distance, "obstacle distance");
  if (obstacle_distance <= 0.0) {
    throw InputError("obstacle distance |delta_obs| must be > 0 for the potential field (got " +
                     format_number(obstacle_distance) + " m): the robot is on the boundary");
  }
}

}  // namespace

double repulsive_potential(double obstacle_distance, double d_plus, const PotentialFieldGains& gains) {
  require_positive_distance(obstacle_distance);
  if (obstacle_distance > d_plus) {
    return 0.0;
  }
  const double inverse_gap = 1.0 / obstacle_distance - 1.0 / d_plus;
  const double gap = obstacle_distance - d_plus;
  return 0.5 * gains.k1 * inverse_gap * inverse_gap + 0.5 * gains.k2 * gap * gap;  // eq. 2.16
}

double repulsive_force(double obstacle_distance, double d_plus, const PotentialFieldGains& gains) {
  require_positive_distance(obstacle_distance);
  if (obstacle_distance > d_plus) {
    return 0.0;
  }
  const double inverse_gap = 1.0 / obstacle_distance - 1.0 / d_plus;
  return gains.k1 * inverse_gap / (obstacle_distance * obstacle_distance) -
         gains.k2 * (obstacle_distance - d_plus);  // eq. 2.17
}

double force_direction(const geometry::PathError& boundary_along, Circumnavigation direction, double d0) {
  const double side = direction == Circumnavigation::clockwise ? 1.0 : -1.0;
  const double distance = std::abs(boundary_along.lateral_distance);
  return geometry::wrap_angle(side * 0.5 * geometry::pi * (1.0 - distance / d0) -
                              boundary_along.heading_error);  // eq. 2.18
}

geometry::UnicycleVelocity potential_field_command(std::span<const ObstacleError> obstacles, const AvoidanceEnvelopes& envelopes,
                                        const PotentialFieldGains& gains) {
  validate(envelopes);
  validate(gains);
  geometry::UnicycleVelocity command;
  for (const ObstacleError& obstacle : obstacles) {
    const double force = repulsive_force(std::abs(obstacle.boundary_along.lateral_distance), envelopes.d_plus, gains);
    if (force == 0.0) {
      continue;
    }
    const double beta = force_direction(obstacle.boundary_along, obstacle.direction, envelopes.d0);
    command.linear += gains.k_linear * force * std::cos(beta);  // eq. 2.19
    command.angular += gains.k_angular / gains.control_point_offset * force * std::sin(beta);
  }
  return command;
}

}  // namespace vsnav::control
