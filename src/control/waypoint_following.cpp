#include "vsnav/control/waypoint_following.hpp"

#include <algorithm>
#include <cmath>

#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/parameter_checks.hpp"

namespace vsnav::control {

void validate(const WaypointFollowingParams& params, const std::string& key_path) {
  require_positive(params.speed, key_path, "speed", "m/s");
  require_positive(params.lookahead, key_path, "lookahead", "m");
  require_in(params.turn_in_place_angle, 0.0, M_PI, key_path, "turn_in_place_angle", true);
  require_positive(params.turn_gain, key_path, "turn_gain", "1/s");
  require_positive(params.max_turn_rate, key_path, "max_turn_rate", "rad/s");
  require_positive(params.slowdown_distance, key_path, "slowdown_distance", "m");
  require_positive(params.min_speed, key_path, "min_speed", "m/s");
  require_positive(params.corner_radius, key_path, "corner_radius", "m");
  require_positive(params.position_tolerance, key_path, "position_tolerance", "m");
  require_positive(params.heading_tolerance, key_path, "heading_tolerance", "rad");
}

WaypointFollower::WaypointFollower(std::vector<Waypoint> waypoints, const WaypointFollowingParams& params)
    : waypoints_(std::move(waypoints)), params_(params) {
  validate(params_);
  if (waypoints_.size() < 2) {
    throw InputError("a path to follow needs two waypoints or more (got " + std::to_string(waypoints_.size()) + ")");
  }
  for (const Waypoint& waypoint : waypoints_) {
    if (!waypoint.position.allFinite() || (waypoint.heading && !std::isfinite(*waypoint.heading))) {
      throw InputError("a waypoint of the path to follow is not finite");
    }
  }
}

void WaypointFollower::next_segment() {
  if (segment_ + 2 == waypoints_.size()) {
    finished_ = true;
  } else {
    ++segment_;
  }
}

Eigen::Vector2d WaypointFollower::pursued_point(const Eigen::Vector2d& position) const {
  const Eigen::Vector2d& a = waypoints_[segment_].position;
  const Eigen::Vector2d& b = target().position;
  const double length = (b - a).norm();
  if (length < 1e-9) {
    return b;
  }
  const Eigen::Vector2d direction = (b - a) / length;
  const double along = std::clamp((position - a).dot(direction), 0.0, length);
  return a + std::min(length, along + params_.lookahead) * direction;
}

geometry::UnicycleVelocity WaypointFollower::command(const geometry::Pose2& world_T_robot) {
  const auto turn_towards = [&](double error) {
    return std::clamp(params_.turn_gain * error, -params_.max_turn_rate, params_.max_turn_rate);
  };
  const Eigen::Vector2d position = world_T_robot.translation();
  while (!finished_) {
    if (turning_) {
      const double error = geometry::angle_difference(*target().heading, world_T_robot.theta);
      if (std::abs(error) >= params_.heading_tolerance) {
        return {0.0, turn_towards(error)};
      }
      turning_ = false;
      next_segment();
      continue;
    }
    const double distance = (target().position - position).norm();
    if (stops_at_target() && distance < params_.position_tolerance) {
      turning_ = target().heading.has_value();
      if (!turning_) {
        next_segment();
      }
      continue;
    }
    if (!stops_at_target() && distance < params_.corner_radius) {
      next_segment();
      continue;
    }
    break;
  }
  if (finished_) {
    return {};
  }
  const Eigen::Vector2d to_point = world_T_robot.inverse() * pursued_point(position);
  const double distance = to_point.norm();
  if (distance < 1e-9) {
    return {};
  }
  const double bearing = std::atan2(to_point.y(), to_point.x());
  if (std::abs(bearing) > params_.turn_in_place_angle) {
    return {0.0, turn_towards(bearing)};
  }
  const double to_stop = stops_at_target() ? (target().position - position).norm() : INFINITY;
  const double speed =
      std::clamp(params_.speed * to_stop / params_.slowdown_distance, params_.min_speed, params_.speed);
  // Pure pursuit: the arc through the pursued point, curvature 2 sin(bearing) / distance.
  return {speed, std::clamp(2.0 * speed * std::sin(bearing) / distance, -params_.max_turn_rate, params_.max_turn_rate)};
}

}  // namespace vsnav::control
