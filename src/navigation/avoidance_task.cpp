#include "vsnav/navigation/avoidance_task.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

#include "vsnav/control/obstacle_envelope.hpp"
#include "vsnav/control/path_following.hpp"
#include "vsnav/control/potential_field.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/navigation/clearance_margin.hpp"
#include "vsnav/navigation/narrow_passage.hpp"

namespace vsnav::navigation {

namespace {

// [m] the boundary of one obstacle moves less than this between two scans (the robot's motion in 0.1 s and
// the segmentation's changes of a boundary), and two obstacles' boundaries are further apart than this within
// the envelopes: the avoided obstacle is the one whose boundary passes this close to its last closest point.
constexpr double kReassociationRadius = 0.5;

// [m] another obstacle inside ξ₀ takes the avoidance over when its returns are this much nearer than the avoided
// one's: less would hand the avoidance back and forth between two obstacles either side of the robot.
constexpr double kNearerByToHandOver = 0.2;

// [m] an avoidance that has not moved the robot this far within avoidance.blocked_timeout is blocked.
constexpr double kProgressDistance = 0.15;

// [rad] an avoidance turning the robot round makes progress by turning this far (within avoidance.blocked_timeout):
// a refusal's way round starts with a turn, which the margin can slow past the timeout, and that way is not blocked.
// Up to kMaxTurnProgress turned without kProgressDistance of travel: past that, the robot turns back and forth in
// place (office 46 of the indoor batch, turning round between two ways for 100 s, until the mission's time-out).
constexpr double kProgressTurn = 0.25;
constexpr double kMaxTurnProgress = 0.5 * geometry::pi;

// [m] two measurements of a passage's middle this close are the same passage (a door's middle moves by a few
// centimetres with the robot's point of view; two doors are more than this apart).
constexpr double kSamePassageDistance = 0.5;

// [m] to the millimetre, for a message.
std::string millimetres(double metres) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(3) << metres;
  return text.str();
}

// The unit direction of travel round `boundary` in `direction` from the robot at `scan_T_robot`.
Eigen::Vector2d way_round_heading(const geometry::CubicBSpline& boundary, const geometry::Pose2& scan_T_robot,
                                  control::Circumnavigation direction, const laser::EnvelopeDistances& envelopes) {
  const laser::ObstacleBoundaryErrors errors =
      laser::obstacle_boundary_errors(boundary, scan_T_robot, direction, envelopes);
  const double angle = scan_T_robot.theta - errors.inner_envelope.heading_error;
  return {std::cos(angle), std::sin(angle)};
}

// Whether the robot faces against the way round on ξ₀ (|α| > π/2): an avoidance that has just turned round.
bool facing_against_way_round(const laser::ObstacleBoundaryErrors& errors) {
  return std::abs(errors.inner_envelope.heading_error) > 0.5 * geometry::pi;
}

control::Circumnavigation opposite(control::Circumnavigation direction) {
  return direction == control::Circumnavigation::clockwise ? control::Circumnavigation::counter_clockwise
                                                           : control::Circumnavigation::clockwise;
}

// The way round an obstacle whose point near the robot is `point` that leaves along `away`, and the heading it
// sets off in from `robot` (at right angles to the obstacle's direction).
std::pair<control::Circumnavigation, Eigen::Vector2d> leaving_along(const Eigen::Vector2d& away,
                                                                    const Eigen::Vector2d& point,
                                                                    const Eigen::Vector2d& robot) {
  const Eigen::Vector2d from_obstacle = (robot - point).normalized();
  const Eigen::Vector2d clockwise(from_obstacle.y(), -from_obstacle.x());  // the obstacle on the right
  if (clockwise.dot(away) > 0.0) {
    return {control::Circumnavigation::clockwise, clockwise};
  }
  return {control::Circumnavigation::counter_clockwise, -clockwise};
}

}  // namespace

AvoidanceTask::AvoidanceTask(const AvoidanceParams& params, double min_passage_width)
    : params_(params),
      envelopes_{params.envelopes.d0, params.envelopes.d_plus},
      straight_line_(params.line_gains, params.linear_velocity, params.release_step),
      min_passage_width_(min_passage_width),
      margin_slide_{.margin = 0.5 * min_passage_width, .band = params.margin_slide_band} {}

// The one being avoided, found again near its last closest point, else the dangerous one.
std::optional<std::size_t> AvoidanceTask::obstacle_to_avoid(
    const ObstacleView& view, const std::optional<std::size_t>& dangerous_obstacle) const {
  if (!((blender_ || next_direction_) && avoided_point_odom_)) {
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
  if (next_direction_) {
    return *next_direction_;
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
    double omega = control::path_following_omega(v, errors.inner_envelope, params_.envelope_gains);
    if (facing_against_way_round(errors)) {
      // Facing against the way round (just turned round): turn towards the obstacle, which stays in the laser's view.
      omega = direction == control::Circumnavigation::clockwise ? std::abs(omega) : -std::abs(omega);
    }
    return {v, omega};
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

// Near the margin, the law's turn into the nearest scan point becomes a turn along it (margin_slide.hpp). Only on a
// passage's middle line, the case it is for, and in a passage wide enough that on its middle the robot is outside
// the band: in one narrower than 2·(margin + band) the middle is all the room there is, within the band of both
// sides, and turning along one side turns the robot into the other.
void AvoidanceTask::slide_along_margin(const ObstacleView& view, const AvoidedErrors& avoided,
                                       Command& command) const {
  if (!avoided.passage_width || *avoided.passage_width < 2.0 * (margin_slide_.margin + margin_slide_.band) ||
      command.linear <= 0.0) {
    return;
  }
  const std::optional<Eigen::Vector2d> nearest =
      nearest_obstacle_point(view.obstacles->clusters(), view.scan_T_robot.translation());
  if (!nearest) {
    return;
  }
  const double way_round_angle = view.scan_T_robot.theta - avoided.errors.inner_envelope.heading_error;
  if (const std::optional<double> angular =
          margin_slide_angular(view.scan_T_robot, *nearest, way_round_angle, command.angular, margin_slide_)) {
    command.angular = *angular;
  }
}

// The errors on ξ₀, or on the middle of the passage when the obstacle stands closer than 2 d₀ to something else
// and the way round goes through it; or the passage ahead on the way round that the robot does not fit through with
// its margin.
AvoidanceTask::AvoidedErrors AvoidanceTask::boundary_errors(const ObstacleView& view, std::size_t obstacle,
                                                            control::Circumnavigation direction) const {
  const geometry::CubicBSpline& boundary = view.obstacles->boundary(obstacle);
  AvoidedErrors avoided;
  avoided.errors = laser::obstacle_boundary_errors(boundary, view.scan_T_robot, direction, envelopes_);
  const double way_round_angle = view.scan_T_robot.theta - avoided.errors.inner_envelope.heading_error;
  const std::optional<NarrowPassage> passage =
      find_narrow_passage(view.scan_T_robot.translation(), view.obstacles->clusters(), obstacle, view.remembered,
                          envelopes_.inner, Eigen::Vector2d(std::cos(way_round_angle), std::sin(way_round_angle)));
  if (!passage) {
    return avoided;
  }
  if (passage->width < min_passage_width_) {
    // Refused once the robot is about to enter it, its middle within d₀: farther off, the way round still bends
    // away from it, and each way round in turn can point at it (from just past a door, the gap between its jamb and
    // a box below it).
    if (lies_ahead(view.scan_T_robot.translation(), way_round_angle, *passage) &&
        (passage->middle() - view.scan_T_robot.translation()).norm() < envelopes_.inner) {
      avoided.too_narrow = passage;
    }
    return avoided;
  }
  avoided.errors.inner_envelope = passage_middle_error(view.scan_T_robot, *passage, way_round_angle);
  avoided.passage_width = passage->width;
  return avoided;
}

// The two sides of `passage`, each with the way round it that leaves the passage, in the order to try them: on the
// first refusal the one heading more towards the goal, on the second the one farther from the side gone round first.
std::vector<AvoidanceTask::PassageSide> AvoidanceTask::passage_sides(const ObstacleView& view,
                                                                     const NarrowPassage& passage,
                                                                     const AvoidanceInputs& inputs) const {
  const Eigen::Vector2d robot = view.scan_T_robot.translation();
  const Eigen::Vector2d from_avoided = passage.across_point - passage.avoided_point;
  const auto [avoided_way, avoided_heading] = leaving_along(-from_avoided, passage.avoided_point, robot);
  const auto [across_way, across_heading] = leaving_along(from_avoided, passage.across_point, robot);
  std::vector<PassageSide> sides{{passage.avoided_point, avoided_way, avoided_heading},
                                 {passage.across_point, across_way, across_heading}};
  if (refused_passage_->refusals == 1 && inputs.goal_T_robot) {
    const Eigen::Vector2d to_goal = view.scan_T_robot.rotation() * inputs.goal_T_robot->inverse().translation();
    if (sides[1].heading.dot(to_goal) > sides[0].heading.dot(to_goal)) {
      std::swap(sides[0], sides[1]);
    }
  } else if (refused_passage_->refusals == 2) {
    const auto from_first = [&](const PassageSide& side) {
      return (view.odom_T_scan * side.point - refused_passage_->first_side_odom).norm();
    };
    if (from_first(sides[1]) > from_first(sides[0])) {
      std::swap(sides[0], sides[1]);
    }
  }
  return sides;
}

// A passage too narrow on this way round. The avoidance goes round one of its sides on the far side, away from the
// passage (passage_sides), then, coming back to the passage, round the other (a remembered point across is gone
// round once the scan shows it again); coming back once more, or blocked on that second way, there is no way
// through (what it returns).
std::optional<std::string> AvoidanceTask::refuse(const ObstacleView& view, const NarrowPassage& passage,
                                                 const AvoidanceInputs& inputs) {
  const Eigen::Vector2d middle = view.odom_T_scan * passage.middle();
  if (refused_passage_ && (middle - refused_passage_->middle_odom).norm() < kSamePassageDistance) {
    ++refused_passage_->refusals;
  } else {
    refused_passage_ = RefusedPassage{middle, Eigen::Vector2d::Zero(), 1};
  }
  refused_passage_->width = passage.width;
  if (refused_passage_->refusals > 2) {
    return no_way_through();
  }
  const PassageSide side = passage_sides(view, passage, inputs).front();
  if (refused_passage_->refusals == 1) {
    refused_passage_->first_side_odom = view.odom_T_scan * side.point;
  }
  avoided_point_odom_ = view.odom_T_scan * side.point;
  next_direction_ = side.direction;
  blocked_way_.reset();  // the way round starts afresh from the passage: one blocked on the way to it is not this one
  blender_.reset();
  mark_progress(inputs);
  return std::nullopt;
}

// Whether going round `boundary` in `direction` heads for the refused passage, within d₊ of the robot.
bool AvoidanceTask::leads_into_refused(const ObstacleView& view, const geometry::CubicBSpline& boundary,
                                       control::Circumnavigation direction) const {
  if (!refused_passage_) {
    return false;
  }
  const Eigen::Vector2d to_middle =
      view.odom_T_scan.inverse() * refused_passage_->middle_odom - view.scan_T_robot.translation();
  return to_middle.norm() < envelopes_.outer &&
         to_middle.dot(way_round_heading(boundary, view.scan_T_robot, direction, envelopes_)) > 0.0;
}

void AvoidanceTask::start(const AvoidanceInputs& inputs) {
  blender_.emplace(params_.envelopes, params_.switching, params_.release_step);
  next_direction_.reset();
  mark_progress(inputs);
  straight_line_.start(inputs.odom_T_robot, inputs.goal_T_robot ? std::optional<Eigen::Vector2d>(
                                                                      inputs.goal_T_robot->inverse().translation())
                                                                : std::nullopt);
}

void AvoidanceTask::end() {
  blender_.reset();
  avoided_point_odom_.reset();
  next_direction_.reset();
  turned_round_ = false;
}

// No progress round the obstacle: something (a wall, another obstacle closer than 2 d₊, against the thesis's
// assumption) blocks this way round. The next tick starts an avoidance of the same obstacle the other way, which has
// twice the timeout: its start turns the robot round (less, and two blocked ways alternate without either moving).
// The second way round a refused passage is the last: it is not turned round (that leads back into the passage),
// and blocked for twice the timeout (time to turn the robot round at its start) it is no way through. While the
// avoidance turns the robot round, a turn is progress too (kProgressTurn).
std::optional<std::string> AvoidanceTask::watch_progress(const AvoidanceInputs& inputs, bool turning_round) {
  if ((inputs.odom_T_robot.translation() - progress_pose_.translation()).norm() > kProgressDistance) {
    turned_without_moving_ = 0.0;
    mark_progress(inputs);
    return std::nullopt;
  }
  const double turned = std::abs(geometry::angle_difference(inputs.odom_T_robot.theta, progress_pose_.theta));
  if (turning_round && turned > kProgressTurn && turned_without_moving_ < kMaxTurnProgress) {
    turned_without_moving_ += turned;
    mark_progress(inputs);
    return std::nullopt;
  }
  const double blocked_for = inputs.stamp - progress_stamp_;
  if (refused_passage_ && refused_passage_->refusals == 2) {
    return blocked_for > 2.0 * params_.blocked_timeout ? std::optional(no_way_through()) : std::nullopt;
  }
  const double allowed = turned_round_ ? 2.0 * params_.blocked_timeout : params_.blocked_timeout;
  if (blocked_for > allowed && blender_->direction()) {
    turn_round(*blender_->direction(), inputs);
  }
  return std::nullopt;
}

void AvoidanceTask::mark_progress(const AvoidanceInputs& inputs) {
  progress_pose_ = inputs.odom_T_robot;
  progress_stamp_ = inputs.stamp;
}

std::string AvoidanceTask::no_way_through() const {
  return "no way through: the only way found is a passage " + millimetres(refused_passage_->width) +
         " m wide, under 2·(robot.radius + safety.min_clearance) = " + millimetres(min_passage_width_) + " m";
}

// The next tick starts an avoidance of the same obstacle the other way round from `direction`.
void AvoidanceTask::turn_round(control::Circumnavigation direction, const AvoidanceInputs& inputs) {
  next_direction_ = opposite(direction);
  turned_round_ = true;
  if (avoided_point_odom_) {
    blocked_way_ = BlockedWay{*avoided_point_odom_, inputs.odom_T_robot.translation(), direction};
  }
  blender_.reset();
  mark_progress(inputs);
}

// After the escape from the obstacle under way the goal task drives again; when its path now touches another
// obstacle first, that one is the dangerous obstacle (THESIS §4 step 4) and the next avoidance is of it, not of the
// one left behind, which keeps the avoidance until the robot is out of its ξ₊.
bool AvoidanceTask::hands_over(const ObstacleView& view, const std::optional<std::size_t>& avoided,
                               const std::optional<std::size_t>& dangerous_obstacle) const {
  if (!(blender_ && blender_->escape_distance() && blender_->lambda() == 0.0 && dangerous_obstacle &&
        avoided_point_odom_) ||
      avoided == dangerous_obstacle) {
    return false;
  }
  const Eigen::Vector2d scan_point = view.odom_T_scan.inverse() * *avoided_point_odom_;
  const geometry::CubicBSpline& dangerous = view.obstacles->boundary(*dangerous_obstacle);
  return (dangerous.project(scan_point).point - scan_point).norm() >= kReassociationRadius;
}

// The obstacle whose ξ₀ the robot is in while it is outside the avoided one's, nearer by kNearerByToHandOver: closer
// than 2 d₊ to the avoided one (against the thesis's assumption), it is the one the robot would touch, and the law
// on the avoided one's envelope does not keep the robot from it. Distances are to the returns: the B-spline through
// a wall's convex chain cuts across the room. In a passage narrower than 2 d₀ the avoidance follows its middle or
// refuses it (boundary_errors): there it is not handed over.
std::optional<std::size_t> AvoidanceTask::enveloping_obstacle(const ObstacleView& view, std::size_t avoided) const {
  if (!blender_) {
    return std::nullopt;
  }
  const Eigen::Vector2d robot = view.scan_T_robot.translation();
  const auto distance_to = [&](std::size_t i) {
    double least = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector2d& point : view.obstacles->points(i)) {
      least = std::min(least, (point - robot).norm());
    }
    return least;
  };
  const double avoided_distance = distance_to(avoided);
  if (avoided_distance <= envelopes_.inner) {
    return std::nullopt;
  }
  std::optional<std::size_t> nearest;
  double best = std::min(envelopes_.inner, avoided_distance - kNearerByToHandOver);
  for (std::size_t i = 0; i < view.obstacles->size(); ++i) {
    if (const double d = distance_to(i); i != avoided && d < best) {
      best = d;
      nearest = i;
    }
  }
  if (nearest && find_narrow_passage(robot, view.obstacles->clusters(), avoided, view.remembered, envelopes_.inner)) {
    return std::nullopt;  // in a passage narrower than 2 d₀: its middle is followed, or it is refused
  }
  return nearest;
}

// Whether going round `boundary` in `direction` goes the way that was blocked, while the robot is within d₊ of
// where: round the same obstacle (its boundary within kReassociationRadius of the point avoided then) that way, or
// round any obstacle back towards where the robot stood blocked. Turned round in a gap, the robot loses the obstacle
// it went round from the laser's view, and a new avoidance of the wall beside it on the goal's side turned it back
// into the gap (corridor 39 of the indoor batch).
bool AvoidanceTask::blocked_before(const ObstacleView& view, const geometry::CubicBSpline& boundary,
                                   control::Circumnavigation direction) const {
  if (!blocked_way_) {
    return false;
  }
  const Eigen::Vector2d robot = view.scan_T_robot.translation();
  const Eigen::Vector2d to_blocked = view.odom_T_scan.inverse() * blocked_way_->robot_odom - robot;
  if (to_blocked.norm() > kProgressDistance && to_blocked.norm() < envelopes_.outer &&
      to_blocked.dot(way_round_heading(boundary, view.scan_T_robot, direction, envelopes_)) > 0.0) {
    return true;
  }
  const Eigen::Vector2d scan_point = view.odom_T_scan.inverse() * blocked_way_->point_odom;
  return blocked_way_->direction == direction && (scan_point - robot).norm() < envelopes_.outer &&
         (boundary.project(scan_point).point - scan_point).norm() < kReassociationRadius;
}

AvoidanceOutput AvoidanceTask::update(const ObstacleView& view, const AvoidanceInputs& inputs) {
  AvoidanceOutput output;
  std::optional<std::size_t> obstacle = obstacle_to_avoid(view, inputs.dangerous_obstacle);
  if (hands_over(view, obstacle, inputs.dangerous_obstacle)) {
    end();
    obstacle = inputs.dangerous_obstacle;
  } else if (const std::optional<std::size_t> enveloping =
                 obstacle ? enveloping_obstacle(view, *obstacle) : std::nullopt) {
    end();
    obstacle = enveloping;
  }
  if (obstacle) {
    const geometry::CubicBSpline& boundary = view.obstacles->boundary(*obstacle);
    control::Circumnavigation direction = way_round(boundary, view.scan_T_robot, inputs.goal_T_robot);
    if (!blender_ && !next_direction_ &&
        (leads_into_refused(view, boundary, direction) || blocked_before(view, boundary, direction))) {
      direction = opposite(direction);  // a new avoidance, by a passage refused or a way blocked: not that way again
    }
    const AvoidedErrors avoided = boundary_errors(view, *obstacle, direction);
    if (avoided.too_narrow) {
      output.no_way_through = refuse(view, *avoided.too_narrow, inputs);
      output.lambda = 1.0;  // held for this tick: the next one goes round another way
      output.avoiding = !output.no_way_through;
      return output;
    }
    const laser::ObstacleBoundaryErrors& errors = avoided.errors;
    output.command = avoidance_command(view, *obstacle, errors, direction);
    slide_along_margin(view, avoided, output.command);
    if (!blender_) {
      start(inputs);
    }
    const control::AvoidanceBlender::Decision decision =
        blender_->update(errors.distance, direction, inputs.goal_angular, output.command.angular, false,
                         !facing_against_way_round(errors));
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
    output.turning_round = facing_against_way_round(errors);
    avoided_point_odom_ = view.odom_T_scan * errors.closest_point;
  }
  if (output.avoiding) {
    output.no_way_through = watch_progress(inputs, output.turning_round);
    output.avoiding = !output.no_way_through;
  }
  if (!output.avoiding) {
    end();
    output.lambda = 0.0;
    output.command = {};
    output.turning_round = false;
  }
  return output;
}

}  // namespace vsnav::navigation
