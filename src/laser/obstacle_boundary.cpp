#include "vsnav/laser/obstacle_boundary.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/parameter_checks.hpp"

namespace vsnav::laser {

namespace {

using geometry::PathError;
using geometry::pi;

// Where the boundary is concave more tightly than an envelope's distance, the offset curve has a cusp and
// χ/(1 − χ d) would blow up; the denominator is kept at least this (|χ_envelope| ≤ 20 |χ_obs|).
constexpr double kMinOffsetFactor = 0.05;

Eigen::Vector2d unit_tangent(const geometry::CubicBSpline& boundary, double u) {
  Eigen::Vector2d d = boundary.derivative(u);
  const double length = d.norm();
  return length > 0.0 ? Eigen::Vector2d(d / length) : Eigen::Vector2d(1.0, 0.0);
}

Eigen::Vector2d left_normal(const Eigen::Vector2d& t) { return {-t.y(), t.x()}; }

}  // namespace

void validate(const EnvelopeDistances& envelopes) {
  require_positive(envelopes.inner, "laser.envelopes", "inner", "m");
  require_positive(envelopes.outer, "laser.envelopes", "outer", "m");
  if (envelopes.outer <= envelopes.inner) {
    throw ConfigError("laser.envelopes.outer", "must exceed inner (d₊ > d₀; got outer " +
                                                   std::to_string(envelopes.outer) + " m, inner " +
                                                   std::to_string(envelopes.inner) + " m)");
  }
}

ObstacleBoundaryErrors obstacle_boundary_errors(const geometry::CubicBSpline& boundary,
                                                const geometry::Pose2& frame_T_robot, Circumnavigation direction,
                                                const EnvelopeDistances& envelopes) {
  validate(envelopes);
  if (!std::isfinite(frame_T_robot.x) || !std::isfinite(frame_T_robot.y) || !std::isfinite(frame_T_robot.theta)) {
    throw InputError("obstacle boundary errors: the robot pose has a non-finite entry");
  }
  // s = +1: the path runs along increasing parameter with the sensor's side (the outside) on its left.
  const double s = direction == Circumnavigation::clockwise ? 1.0 : -1.0;
  const Eigen::Vector2d robot = frame_T_robot.translation();
  const geometry::CurveProjection foot = boundary.project(robot);

  ObstacleBoundaryErrors errors;
  errors.closest_point = foot.point;
  errors.parameter = foot.parameter;
  const Eigen::Vector2d offset = robot - foot.point;
  errors.distance = offset.norm();

  // Beyond an end: the foot is the end point and the robot lies past it along the end tangent.
  const bool at_start = foot.parameter <= 0.0;
  const bool at_end = foot.parameter >= boundary.max_parameter();
  if (at_start || at_end) {
    const Eigen::Vector2d outward = unit_tangent(boundary, foot.parameter) * (at_end ? 1.0 : -1.0);
    errors.on_end_cap = offset.dot(outward) > 1e-12;
  }

  const auto on_offset = [&](double d, double delta_obs, double path_angle, double chi) {
    return PathError{delta_obs - s * d, geometry::angle_difference(frame_T_robot.theta, path_angle), chi};
  };
  if (errors.on_end_cap) {
    // The circle around the end point E through the robot, travelled in the sense of circumnavigation: its
    // tangent is the outward normal n turned by −s·90°, and it turns right (clockwise) for s = +1.
    const Eigen::Vector2d n = offset / errors.distance;
    const double path_angle = std::atan2(n.y(), n.x()) - s * pi / 2.0;
    const double delta_obs = s * errors.distance;
    errors.boundary = on_offset(0.0, delta_obs, path_angle, -s / errors.distance);
    errors.inner_envelope = on_offset(envelopes.inner, delta_obs, path_angle, -s / envelopes.inner);
    errors.outer_envelope = on_offset(envelopes.outer, delta_obs, path_angle, -s / envelopes.outer);
    return errors;
  }
  const double path_angle = direction == Circumnavigation::clockwise ? foot.tangent_angle : foot.tangent_angle + pi;
  const double chi_obs = s * foot.curvature;  // reversing the direction flips the sense of turning
  const double delta_obs = s * foot.signed_distance;
  const auto offset_curvature = [&](double d) {
    return chi_obs / std::max(1.0 - chi_obs * s * d, kMinOffsetFactor);
  };
  errors.boundary = on_offset(0.0, delta_obs, path_angle, chi_obs);
  errors.inner_envelope = on_offset(envelopes.inner, delta_obs, path_angle, offset_curvature(envelopes.inner));
  errors.outer_envelope = on_offset(envelopes.outer, delta_obs, path_angle, offset_curvature(envelopes.outer));
  return errors;
}

Circumnavigation heading_circumnavigation(const geometry::CubicBSpline& boundary, const geometry::Pose2& frame_T_robot) {
  const geometry::CurveProjection foot = boundary.project(frame_T_robot.translation());
  const double alpha = geometry::angle_difference(frame_T_robot.theta, foot.tangent_angle);
  return std::abs(alpha) <= pi / 2.0 ? Circumnavigation::clockwise : Circumnavigation::counter_clockwise;
}

std::vector<Eigen::Vector2d> envelope_polyline(const geometry::CubicBSpline& boundary, double distance,
                                               std::size_t samples_per_piece) {
  require_positive(distance, "", "envelope distance", "m");
  if (samples_per_piece < 1) {
    throw InputError("envelope_polyline: samples_per_piece must be ≥ 1");
  }
  const auto samples = static_cast<double>(samples_per_piece);
  std::vector<Eigen::Vector2d> points;
  const auto add_cap = [&](const Eigen::Vector2d& centre, double from_angle) {
    for (std::size_t k = 0; k <= samples_per_piece; ++k) {
      const double angle = from_angle - pi * static_cast<double>(k) / samples;
      points.push_back(centre + distance * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
    }
  };
  const Eigen::Vector2d t0 = unit_tangent(boundary, 0.0);
  add_cap(boundary.point(0.0), std::atan2(t0.y(), t0.x()) - pi / 2.0);  // from behind the start round to its left
  const double u_max = boundary.max_parameter();
  const std::size_t steps = boundary.segment_count() * samples_per_piece;
  for (std::size_t k = 1; k < steps; ++k) {
    const double u = u_max * static_cast<double>(k) / static_cast<double>(steps);
    points.push_back(boundary.point(u) + distance * left_normal(unit_tangent(boundary, u)));
  }
  const Eigen::Vector2d tn = unit_tangent(boundary, u_max);
  add_cap(boundary.point(u_max), std::atan2(tn.y(), tn.x()) + pi / 2.0);  // from its left round to behind the end
  return points;
}

}  // namespace vsnav::laser
