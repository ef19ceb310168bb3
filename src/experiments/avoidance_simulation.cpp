#include "vsnav/experiments/avoidance_simulation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "vsnav/error.hpp"
#include "vsnav/control/motion_prediction.hpp"
#include "vsnav/geometry/cubic_bspline.hpp"
#include "vsnav/geometry/path_error.hpp"
#include "vsnav/geometry/polyline.hpp"

namespace vsnav::experiments {

namespace {

std::string number(double value) {
  std::ostringstream stream;
  stream << value;
  return stream.str();
}

void require_positive(double value, const char* name) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw ConfigError(std::string("avoidance.") + name, "must be > 0 (got " + number(value) + ")");
  }
}

// The obstacle's outline: the boundary spline sampled finely; the polygon closes it with the chord from
// its last point back to its first.
std::vector<Eigen::Vector2d> sampled_outline(const geometry::CubicBSpline& boundary) {
  std::vector<Eigen::Vector2d> outline;
  const int samples = 100 * static_cast<int>(boundary.segment_count());
  for (int i = 0; i <= samples; ++i) {
    outline.push_back(boundary.point(boundary.max_parameter() * i / samples));
  }
  return outline;
}

bool inside_polygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

// Distance from the robot's centre to the closed outline, negative inside the obstacle.
double clearance_to(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& outline) {
  double distance = geometry::point_segment_distance(p, outline.back(), outline.front());
  for (std::size_t i = 0; i + 1 < outline.size(); ++i) {
    distance = std::min(distance, geometry::point_segment_distance(p, outline[i], outline[i + 1]));
  }
  return inside_polygon(p, outline) ? -distance : distance;
}

std::string direction_name(control::Circumnavigation direction) {
  return direction == control::Circumnavigation::clockwise ? "clockwise" : "counter-clockwise";
}

}  // namespace

void validate(const AvoidanceScenario& scenario) {
  require_positive(scenario.linear_velocity, "linear_velocity");
  require_positive(scenario.sample_time, "sample_time");
  require_positive(scenario.duration, "duration");
  if (!std::isfinite(scenario.prediction_horizon) || scenario.prediction_horizon < 0.0) {
    throw ConfigError("avoidance.prediction_horizon",
                      "must be >= 0 s (got " + number(scenario.prediction_horizon) + ")");
  }
  require_positive(scenario.robot_radius, "robot_radius");
  if (scenario.line_direction.norm() == 0.0 || !scenario.line_direction.allFinite()) {
    throw ConfigError("avoidance.line_direction", "must be a finite non-zero vector");
  }
  if (scenario.boundary_points.size() < 3) {
    throw ConfigError("avoidance.boundary_points", "needs at least 3 points to enclose an obstacle (got " +
                                                       std::to_string(scenario.boundary_points.size()) + ")");
  }
  control::validate(scenario.envelopes, "avoidance");
  control::validate(scenario.line_gains, "avoidance.line_gains");
  control::validate(scenario.envelope_gains, "avoidance.envelope_gains");
  control::validate(scenario.potential_field, "avoidance.potential_field");
  control::validate(scenario.limits, "avoidance.limits");
  if (scenario.robot_radius >= scenario.envelopes.d0) {
    throw ConfigError("avoidance.robot_radius", "must be < d0 = " + number(scenario.envelopes.d0) +
                                                    " m (got " + number(scenario.robot_radius) +
                                                    "), or following the envelope would touch the obstacle");
  }
}

AvoidanceRun simulate_avoidance(const AvoidanceScenario& scenario) {
  validate(scenario);
  const geometry::CubicBSpline boundary(scenario.boundary_points);
  const std::vector<Eigen::Vector2d> outline = sampled_outline(boundary);
  const Eigen::Vector2d goal_direction = scenario.line_direction.normalized();
  double obstacle_far_end = -1e300;  // farthest extent of the obstacle along the line
  for (const Eigen::Vector2d& p : outline) {
    obstacle_far_end = std::max(obstacle_far_end, goal_direction.dot(p - scenario.line_point));
  }

  // The errors on ξ₀ and the avoidance command at a pose, for a way round.
  const auto envelope_error_at = [&](const geometry::CurveProjection& projection, double heading,
                                     control::Circumnavigation direction) {
    const geometry::PathError along =
        control::boundary_error_along(geometry::path_error(projection, heading), direction);
    return control::envelope_error(along, direction, scenario.envelopes.d0);
  };
  const auto avoidance_command = [&](const geometry::CurveProjection& projection, double heading,
                                     control::Circumnavigation direction) -> geometry::UnicycleVelocity {
    const double v = scenario.linear_velocity;
    if (scenario.method == AvoidanceMethod::path_following) {
      return {v, control::path_following_omega(v, envelope_error_at(projection, heading, direction),
                                               scenario.envelope_gains)};
    }
    if (projection.signed_distance == 0.0) {
      return {};
    }
    const geometry::PathError along =
        control::boundary_error_along(geometry::path_error(projection, heading), direction);
    const std::array<control::ObstacleError, 1> obstacles{control::ObstacleError{along, direction}};
    return control::potential_field_command(obstacles, scenario.envelopes, scenario.potential_field);
  };

  control::AvoidanceBlender blender(scenario.envelopes, scenario.switching, scenario.release_step);
  AvoidanceRun run;
  AvoidanceSummary& summary = run.summary;
  summary.min_clearance_m = 1e300;
  summary.direction = "none";
  geometry::Pose2 pose = scenario.start;
  geometry::UnicycleVelocity previous{};
  double previous_lambda = 0.0;
  const double v = scenario.linear_velocity;
  const int steps = static_cast<int>(std::ceil(scenario.duration / scenario.sample_time));
  for (int k = 0; k <= steps; ++k) {
    AvoidanceSample sample;
    sample.t = k * scenario.sample_time;
    sample.pose = pose;
    const Eigen::Vector2d position = pose.translation();

    // Goal task: follow the line (eq. 2.11 with χ = 0).
    sample.line = geometry::path_error(geometry::project_on_line(position, scenario.line_point, goal_direction), pose.theta);
    sample.goal = {v, control::path_following_omega(v, sample.line, scenario.line_gains)};

    // Obstacle: errors on the boundary, then on ξ₀ for the way round (kept while an avoidance is under way).
    const geometry::CurveProjection projection = boundary.project(position);
    sample.obstacle_distance = std::abs(projection.signed_distance);
    const control::Circumnavigation candidate = control::choose_circumnavigation(
        projection.tangent_angle, projection.signed_distance, goal_direction, pose.theta, scenario.tie_direction);
    const control::Circumnavigation direction = blender.direction().value_or(candidate);
    sample.envelope = envelope_error_at(projection, pose.theta, direction);
    sample.avoidance = avoidance_command(projection, pose.theta, direction);

    // Predictive direct switching (docs/control.md): switch now if waiting one more step would let the
    // avoidance, turning within the limits from there, enter ξ₀.
    bool entry_predicted = false;
    if (scenario.switching == control::SwitchingMode::direct && !blender.direction() &&
        sample.obstacle_distance < scenario.envelopes.d_plus && scenario.prediction_horizon > 0.0) {
      const geometry::UnicycleVelocity waiting =
          control::limit_command(sample.goal, previous, scenario.limits, scenario.sample_time);
      const geometry::Pose2 next = geometry::integrate_unicycle(pose, waiting, scenario.sample_time);
      const auto distance = [&](const geometry::Pose2& p) {
        return std::abs(boundary.project(p.translation()).signed_distance);
      };
      const auto avoid = [&](const geometry::Pose2& p) {
        return avoidance_command(boundary.project(p.translation()), p.theta, candidate);
      };
      const int horizon_steps = static_cast<int>(std::ceil(scenario.prediction_horizon / scenario.sample_time));
      const double predicted = std::min(
          distance(next), control::predict_min_distance(next, waiting, avoid, distance, scenario.limits,
                                                        scenario.sample_time, horizon_steps));
      entry_predicted = predicted < scenario.envelopes.d0;
    }

    const control::AvoidanceBlender::Decision decision = blender.update(
        sample.obstacle_distance, candidate, sample.goal.angular, sample.avoidance.angular, entry_predicted);
    if (decision.direction && summary.direction == "none") {
      summary.direction = direction_name(*decision.direction);
    }
    sample.lambda = decision.lambda;
    sample.escaped = decision.escaped;
    sample.applied = control::limit_command(control::blend(sample.goal, sample.avoidance, decision.lambda), previous,
                                            scenario.limits, scenario.sample_time);
    sample.clearance = clearance_to(position, outline);

    summary.min_clearance_m = std::min(summary.min_clearance_m, sample.clearance);
    summary.max_abs_omega = std::max(summary.max_abs_omega, std::abs(sample.applied.angular));
    if (k > 0) {
      summary.max_lambda_step = std::max(summary.max_lambda_step, std::abs(sample.lambda - previous_lambda));
    }
    previous_lambda = sample.lambda;
    previous = sample.applied;
    run.samples.push_back(sample);
    pose = geometry::integrate_unicycle(pose, sample.applied, scenario.sample_time);
  }
  const AvoidanceSample& last = run.samples.back();
  summary.final_lateral_error_m = std::abs(last.line.lateral_distance);
  summary.collided = summary.min_clearance_m < scenario.robot_radius;
  summary.went_round =
      goal_direction.dot(last.pose.translation() - scenario.line_point) > obstacle_far_end + scenario.robot_radius;
  return run;
}

}  // namespace vsnav::experiments
