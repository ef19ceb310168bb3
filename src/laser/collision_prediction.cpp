#include "vsnav/laser/collision_prediction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/polyline.hpp"
#include "vsnav/laser/laser_parameters.hpp"
#include "vsnav/parameter_checks.hpp"

namespace vsnav::laser {

namespace {

bool inside_polygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

struct Nearest {
  double clearance = std::numeric_limits<double>::infinity();
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  std::size_t obstacle = 0;
};

// The obstacle point nearest the footprint at `frame_T_robot`, each group moved by its velocity times `time` [s]
// (no velocities: all still).
Nearest nearest_point(const geometry::Pose2& frame_T_robot, const Footprint& footprint, const PointGroups& obstacles,
                      std::span<const Eigen::Vector2d> velocities = {}, double time = 0.0) {
  const geometry::Pose2 robot_T_frame = frame_T_robot.inverse();
  const Eigen::Matrix2d rotation = robot_T_frame.rotation();
  const Eigen::Vector2d translation = robot_T_frame.translation();
  Nearest nearest;
  for (std::size_t g = 0; g < obstacles.size(); ++g) {
    const Eigen::Vector2d moved = velocities.empty() ? Eigen::Vector2d::Zero() : Eigen::Vector2d(time * velocities[g]);
    for (const Eigen::Vector2d& point : obstacles[g]) {
      const double clearance = footprint.clearance(rotation * (point + moved) + translation);
      if (clearance < nearest.clearance) {
        nearest = {clearance, point + moved, g};
      }
    }
  }
  return nearest;
}

void require_finite_pose(const geometry::Pose2& pose, const char* what) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta)) {
    throw InputError(std::string("collision prediction: ") + what + " has a non-finite entry");
  }
}

}  // namespace

double least_clearance(const geometry::Pose2& frame_T_robot, const Footprint& footprint, const PointGroups& obstacles) {
  return nearest_point(frame_T_robot, footprint, obstacles).clearance;
}

Footprint Footprint::disk(double radius) {
  require_positive(radius, "laser.collision.footprint", "radius", "m");
  return Footprint(radius, {}, radius);
}

Footprint Footprint::polygon(std::vector<Eigen::Vector2d> vertices) {
  const std::string key = "laser.collision.footprint.polygon";
  if (vertices.size() < 3) {
    throw ConfigError(key, "needs at least 3 vertices (got " + std::to_string(vertices.size()) + ")");
  }
  double twice_area = 0.0;
  double reach = 0.0;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    if (!vertices[i].allFinite()) {
      throw ConfigError(key, "vertex " + std::to_string(i) + " is not finite");
    }
    const Eigen::Vector2d& a = vertices[i];
    const Eigen::Vector2d& b = vertices[(i + 1) % vertices.size()];
    twice_area += a.x() * b.y() - a.y() * b.x();
    reach = std::max(reach, a.norm());
  }
  if (std::abs(twice_area) < 1e-12) {
    throw ConfigError(key, "has zero area; give the outline of the robot in the robot frame [m]");
  }
  return Footprint(0.0, std::move(vertices), reach);
}

double Footprint::clearance(const Eigen::Vector2d& robot_point) const {
  if (is_disk()) {
    return std::max(robot_point.norm() - radius_, 0.0);
  }
  if (inside_polygon(vertices_, robot_point)) {
    return 0.0;
  }
  double clearance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    clearance = std::min(clearance, geometry::point_segment_distance(robot_point, vertices_[i],
                                                                     vertices_[(i + 1) % vertices_.size()]));
  }
  return clearance;
}

void validate(const CollisionPredictionParams& params, std::string_view key_path) {
  collision_prediction_parameters().validate(params, key_path);
}

std::optional<PredictedContact> predict_collision(const geometry::Pose2& frame_T_robot, const ControlFunction& control,
                                                  const Footprint& footprint, const PointGroups& obstacles,
                                                  const CollisionPredictionParams& params) {
  return predict_collision(frame_T_robot, control, footprint, obstacles, {}, params);
}

std::optional<PredictedContact> predict_collision(const geometry::Pose2& frame_T_robot, const ControlFunction& control,
                                                  const Footprint& footprint, const PointGroups& obstacles,
                                                  std::span<const Eigen::Vector2d> velocities,
                                                  const CollisionPredictionParams& params) {
  validate(params);
  require_finite_pose(frame_T_robot, "the start pose");
  if (!velocities.empty() && velocities.size() != obstacles.size()) {
    throw InputError("collision prediction: " + std::to_string(velocities.size()) + " velocities for " +
                     std::to_string(obstacles.size()) + " obstacles");
  }
  double obstacle_speed = 0.0;  // [m/s] the fastest obstacle's
  for (const Eigen::Vector2d& velocity : velocities) {
    if (!velocity.allFinite()) {
      throw InputError("collision prediction: an obstacle's velocity is not finite");
    }
    obstacle_speed = std::max(obstacle_speed, velocity.norm());
  }
  if (obstacles.all_points().empty()) {
    return std::nullopt;
  }
  geometry::Pose2 pose = frame_T_robot;
  double time = 0.0;
  while (time < params.horizon) {
    const geometry::UnicycleVelocity input = control(pose, time);
    if (!std::isfinite(input.linear) || !std::isfinite(input.angular)) {
      throw InputError("collision prediction: the control function returned a non-finite command at t = " +
                       std::to_string(time) + " s");
    }
    // A disk turns in place without moving; a polygon's farthest point moves at up to |ω| · reach.
    const double speed_bound = std::abs(input.linear) + obstacle_speed +
                               (footprint.is_disk() ? 0.0 : std::abs(input.angular) * footprint.reach());
    const double tick_end = std::min(time + params.control_period, params.horizon);
    while (true) {
      const Nearest nearest = nearest_point(pose, footprint, obstacles, velocities, time);
      if (nearest.clearance <= params.contact_tolerance) {
        return PredictedContact{time, nearest.point, nearest.obstacle, pose};
      }
      if (time >= tick_end) {
        break;
      }
      // Conservative advancement: within clearance / speed_bound no footprint point can reach an obstacle point,
      // nor one of them the footprint.
      const double step = speed_bound > 0.0 ? std::min(nearest.clearance / speed_bound, tick_end - time)
                                            : tick_end - time;
      pose = geometry::unicycle_motion(pose, input.linear, input.angular, step);
      time = std::min(time + step, tick_end);
    }
  }
  return std::nullopt;
}

}  // namespace vsnav::laser
