#include "vsnav/navigation/clearance_margin.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>

#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/unicycle_velocity.hpp"

namespace vsnav::navigation {

Command keep_clearance_margin(const Command& command, const geometry::Pose2& frame_T_robot, double radius,
                              const laser::PointGroups& obstacles, const ClearanceMarginParams& params,
                              const laser::CollisionPredictionParams& prediction) {
  if (command.linear == 0.0 || obstacles.empty()) {
    return command;
  }
  const laser::Footprint grown = laser::Footprint::disk(radius + params.min_clearance);
  laser::CollisionPredictionParams slowdown = prediction;
  slowdown.horizon = params.slowdown_time;
  const laser::ControlFunction hold = [command](const geometry::Pose2&, double) { return command; };
  const std::optional<laser::PredictedContact> contact =
      laser::predict_collision(frame_T_robot, hold, grown, obstacles, slowdown);
  if (!contact) {
    return command;
  }
  Command regulated = command;
  if (contact->time > 0.0) {
    regulated.linear *= contact->time / params.slowdown_time;
    return regulated;
  }
  // Inside the margin already: only a motion that does not bring the body closer.
  const laser::Footprint body = laser::Footprint::disk(radius);
  const double now = laser::least_clearance(frame_T_robot, body, obstacles);
  const geometry::Pose2 next = geometry::integrate_unicycle(frame_T_robot, command, prediction.control_period);
  if (laser::least_clearance(next, body, obstacles) < now) {
    regulated.linear = 0.0;
  }
  return regulated;
}

std::optional<Eigen::Vector2d> nearest_obstacle_point(const laser::PointGroups& obstacles,
                                                      const Eigen::Vector2d& robot) {
  const std::span<const Eigen::Vector2d> points = obstacles.all_points();
  if (points.empty()) {
    return std::nullopt;
  }
  return *std::min_element(points.begin(), points.end(), [&](const auto& a, const auto& b) {
    return (a - robot).squaredNorm() < (b - robot).squaredNorm();
  });
}

double turn_along_point(const Eigen::Vector2d& to_point, double travel) {
  const Eigen::Vector2d heading(std::cos(travel), std::sin(travel));
  Eigen::Vector2d along(-to_point.y(), to_point.x());
  if (along.dot(heading) < 0.0) {
    along = -along;
  }
  return geometry::angle_difference(std::atan2(along.y(), along.x()), travel);
}

std::optional<double> turn_along_margin(const Command& command, const geometry::Pose2& frame_T_robot, double radius,
                                        const laser::PointGroups& obstacles, const ClearanceMarginParams& params,
                                        bool turning_round) {
  const Eigen::Vector2d robot = frame_T_robot.translation();
  const std::optional<Eigen::Vector2d> nearest = nearest_obstacle_point(obstacles, robot);
  if (command.linear == 0.0 || !nearest) {
    return std::nullopt;
  }
  const Eigen::Vector2d from_nearest = robot - *nearest;
  if (!(from_nearest.norm() - radius < params.min_clearance) || from_nearest.norm() < 1e-9) {
    return std::nullopt;
  }
  const double travel = command.linear > 0.0 ? frame_T_robot.theta : frame_T_robot.theta + geometry::pi;
  if (Eigen::Vector2d(std::cos(travel), std::sin(travel)).dot(from_nearest) >= 0.0) {
    return std::nullopt;  // moving away already
  }
  const double turn = turn_along_point(-from_nearest, travel);
  // Turning round, the command turning the other way: the other direction along the point, its way. Otherwise a
  // command's turn away from the nearer direction is its law regulating on a path, not a turn round.
  if (turning_round && command.angular * turn < 0.0) {
    return turn > 0.0 ? turn - geometry::pi : turn + geometry::pi;
  }
  return turn;
}

}  // namespace vsnav::navigation
