#include "vsnav/navigation/avoidance_task.hpp"

#include <algorithm>
#include <vector>

#include "vsnav/control/obstacle_envelope.hpp"
#include "vsnav/control/path_following.hpp"
#include "vsnav/control/potential_field.hpp"
#include "vsnav/navigation/narrow_passage.hpp"

namespace vsnav::navigation {

namespace {

// [m] the boundary of one obstacle moves less than this between two scans (the robot's motion in 0.1 s and
// the segmentation's changes of a boundary), and two obstacles' boundaries are further apart than this within
// the envelopes: the avoided obstacle is the one whose boundary passes this close to its last closest point.
constexpr double kReassociationRadius = 0.5;

// [m] an avoidance that has not moved the robot this far within avoidance.blocked_timeout is blocked.
constexpr double kProgressDistance = 0.15;

control::Circumnavigation opposite(control::Circumnavigation direction) {
  return direction == control::Circumnavigation::clockwise ? control::Circumnavigation::counter_clockwise
                                                           : control::Circumnavigation::clockwise;
}

}  // namespace

AvoidanceTask::AvoidanceTask(const AvoidanceParams& params)
    : params_(params),
      envelopes_{params.envelopes.d0, params.envelopes.d_plus},
      straight_line_(params.line_gains, params.linear_velocity, params.release_step) {}

// The one being avoided, found again near its last closest point, else the dangerous one.
std::optional<std::size_t> AvoidanceTask::obstacle_to_avoid(
    const ObstacleView& view, const std::optional<std::size_t>& dangerous_obstacle) const {
  if (!((blender_ || reversed_direction_) && avoided_point_odom_)) {
    return dangerous_obstacle;
  }
  const Eigen::Vector2d scan_point = view.odom_T_scan.inverse() * *avoided_point_odom_;
  std::optional<std::size_t> obstacle;
  double best = kReassociationRadius;
  for (std::size_t i = 0; i < view.obstacles->size(); ++i) {
    const double d = (view.obstacles->boundary(i).project(scan_point).point - scan_point).norm();
    if (d < best) {
      best = d;
      obstacle = i;
    }
  }
  return obstacle;
}

// The way round of the avoidance under way, or of the reversal, or on the goal's side (THESIS §5), or, the goal
// unknown, the side the robot is heading to.
control::Circumnavigation AvoidanceTask::way_round(const geometry::CubicBSpline& boundary,
                                                   const geometry::Pose2& scan_T_robot,
                                                   const std::optional<geometry::Pose2>& goal_T_robot) const {
  if (blender_ && blender_->direction()) {
    return *blender_->direction();
  }
  if (reversed_direction_) {
    return *reversed_direction_;
  }
  if (goal_T_robot) {
    const geometry::CurveProjection projection = boundary.project(scan_T_robot.translation());
    const Eigen::Vector2d goal_direction = scan_T_robot.rotation() * goal_T_robot->inverse().translation();
    return control::choose_circumnavigation(projection.tangent_angle, projection.signed_distance, goal_direction,
                                            scan_T_robot.theta);
  }
  return laser::heading_circumnavigation(boundary, scan_T_robot);
}

// q̇_co: envelope following on ξ₀ (eq. 2.11), or the potentials of every obstacle within d₊ added up (eq. 2.19),
// each gone round on its own side.
Command AvoidanceTask::avoidance_command(const ObstacleView& view, std::size_t obstacle,
                                         const laser::ObstacleBoundaryErrors& errors,
                                         control::Circumnavigation direction) const {
  const double v = params_.linear_velocity;
  if (params_.method == AvoidanceMethod::path_following) {
    return {v, control::path_following_omega(v, errors.inner_envelope, params_.envelope_gains)};
  }
  if (errors.distance <= 0.0) {
    return {};
  }
  std::vector<control::ObstacleError> near;
  near.push_back({errors.boundary, direction});
  for (std::size_t i = 0; i < view.obstacles->size(); ++i) {
    if (i == obstacle) {
      continue;
    }
    const geometry::CubicBSpline& other = view.obstacles->boundary(i);
    const geometry::Circumnavigation side = laser::heading_circumnavigation(other, view.scan_T_robot);
    const laser::ObstacleBoundaryErrors e = laser::obstacle_boundary_errors(other, view.scan_T_robot, side, envelopes_);
    if (e.distance > 0.0 && e.distance < params_.envelopes.d_plus) {
      near.push_back({e.boundary, side});
    }
  }
  return control::potential_field_command(near, params_.envelopes, params_.potential_field);
}

// The errors on ξ₀, or on the middle of the passage when the obstacle stands closer than 2 d₀ to something else.
laser::ObstacleBoundaryErrors AvoidanceTask::boundary_errors(const ObstacleView& view, std::size_t obstacle,
                                                             control::Circumnavigation direction) const {
  const geometry::CubicBSpline& boundary = view.obstacles->boundary(obstacle);
  const laser::ObstacleBoundaryErrors errors =
      laser::obstacle_boundary_errors(boundary, view.scan_T_robot, direction, envelopes_);
  const std::optional<double> half_width =
      passage_half_width(view.scan_T_robot.translation(), errors.closest_point, view.obstacles->clusters(), obstacle,
                         view.remembered, envelopes_.inner);
  if (!half_width) {
    return errors;
  }
  return laser::obstacle_boundary_errors(boundary, view.scan_T_robot, direction, {*half_width, envelopes_.outer});
}

void AvoidanceTask::start(const AvoidanceInputs& inputs) {
  blender_.emplace(params_.envelopes, params_.switching, params_.release_step);
  reversed_direction_.reset();
  progress_point_ = inputs.odom_T_robot.translation();
  progress_stamp_ = inputs.stamp;
  straight_line_.start(inputs.odom_T_robot, inputs.goal_T_robot ? std::optional<Eigen::Vector2d>(
                                                                      inputs.goal_T_robot->inverse().translation())
                                                                : std::nullopt);
}

void AvoidanceTask::end() {
  blender_.reset();
  avoided_point_odom_.reset();
  reversed_direction_.reset();
}

// No progress round the obstacle: something (a wall, another obstacle closer than 2 d₊, against the thesis's
// assumption) blocks this way round. The next tick starts an avoidance of the same obstacle the other way.
void AvoidanceTask::watch_progress(const AvoidanceInputs& inputs) {
  if ((inputs.odom_T_robot.translation() - progress_point_).norm() > kProgressDistance) {
    progress_point_ = inputs.odom_T_robot.translation();
    progress_stamp_ = inputs.stamp;
  } else if (inputs.stamp - progress_stamp_ > params_.blocked_timeout && blender_->direction()) {
    reversed_direction_ = opposite(*blender_->direction());
    blender_.reset();
    progress_point_ = inputs.odom_T_robot.translation();
    progress_stamp_ = inputs.stamp;
  }
}

AvoidanceOutput AvoidanceTask::update(const ObstacleView& view, const AvoidanceInputs& inputs) {
  AvoidanceOutput output;
  const std::optional<std::size_t> obstacle = obstacle_to_avoid(view, inputs.dangerous_obstacle);
  if (obstacle) {
    const geometry::CubicBSpline& boundary = view.obstacles->boundary(*obstacle);
    const control::Circumnavigation direction = way_round(boundary, view.scan_T_robot, inputs.goal_T_robot);
    const laser::ObstacleBoundaryErrors errors = boundary_errors(view, *obstacle, direction);
    output.command = avoidance_command(view, *obstacle, errors, direction);
    if (!blender_) {
      start(inputs);
    }
    const control::AvoidanceBlender::Decision decision =
        blender_->update(errors.distance, direction, inputs.goal_angular, output.command.angular);
    output.lambda = decision.lambda;
    output.avoiding = decision.avoiding;
    if (params_.deactivation == DeactivationRule::straight_line && decision.avoiding) {
      if (const std::optional<double> bound =
              straight_line_.lambda_bound(output.lambda, output.command.angular, inputs.odom_T_robot)) {
        output.lambda = std::min(output.lambda, *bound);
        output.avoiding = output.lambda > 0.0;
      }
    }
    output.path_error = errors.inner_envelope;
    output.obstacle_distance = errors.distance;
    output.obstacle = *obstacle;
    output.clockwise = direction == control::Circumnavigation::clockwise;
    avoided_point_odom_ = view.odom_T_scan * errors.closest_point;
  }
  if (!output.avoiding) {
    end();
    output.lambda = 0.0;
    output.command = {};
  } else {
    watch_progress(inputs);
  }
  return output;
}

}  // namespace vsnav::navigation
