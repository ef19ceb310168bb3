#include "vsnav/navigation/safety_guard.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "vsnav/control/unicycle.hpp"
#include "vsnav/navigation/clearance_margin.hpp"
#include "vsnav/navigation/seen_motion.hpp"

namespace vsnav::navigation {

namespace {

// [1/s] the turn rate out of the margin per radian of heading to turn.
constexpr double kMarginTurnGain = 2.0;

// The turn rates tried on each side of the command's when the margin slows it (safety.steer_rate apart at most),
// and the fraction of the command's speed a wider one must add to be taken over a narrower one.
constexpr int kSteerSteps = 4;
constexpr double kSteerGain = 0.1;

// A moving track the laser has lost stands for a circle of this many points, of its radius but at least this [m].
constexpr int kCoastingCirclePoints = 16;
constexpr double kLeastCoastingRadius = 0.15;

laser::CollisionPredictionParams emergency_prediction(const SafetyParams& safety) {
  laser::CollisionPredictionParams emergency = safety.prediction;
  emergency.horizon = safety.emergency_time;
  return emergency;
}

laser::CollisionPredictionParams yield_prediction(const NavigatorConfig& config) {
  laser::CollisionPredictionParams yield = config.safety.prediction;
  yield.horizon = config.tracking.yield_time;
  return yield;
}

// The memory keeps one point per cell: the surface it stands for may be up to half the cell's diagonal nearer (a
// box's corner between two kept points), so the margin to remembered points is that much wider.
ClearanceMarginParams remembered_points_margin(const SafetyParams& safety) {
  ClearanceMarginParams margin = safety.margin;
  margin.min_clearance += 0.5 * std::sqrt(2.0) * safety.memory.cell_size;
  return margin;
}

}  // namespace

SafetyGuard::SafetyGuard(const NavigatorConfig& config)
    : enabled_(config.avoidance.enabled),
      limits_(config.robot.limits),
      radius_(config.robot.radius),
      footprint_(laser::Footprint::disk(config.robot.radius)),
      emergency_(emergency_prediction(config.safety)),
      margin_(config.safety.margin),
      yield_(yield_prediction(config)),
      remembered_margin_(remembered_points_margin(config.safety)),
      evasion_(config) {}

// Held inside the margin, the behaviour's own turn may keep the robot facing into it (its law regulates on the
// path, not on the margin): turn in place towards the direction along the nearest point, seen now or remembered (the
// one the command turns to while an avoidance turns the robot round), at kMarginTurnGain per radian, within the
// base's limits.
std::optional<double> SafetyGuard::turn_out_of_margin(const Command& wanted, double dt, const ObstacleView& view,
                                                      bool turning_round) const {
  const laser::PointGroups* nearest = &view.obstacles->clusters();
  if (view.remembered && laser::least_clearance(view.scan_T_robot, footprint_, *view.remembered) <
                             laser::least_clearance(view.scan_T_robot, footprint_, *nearest)) {
    nearest = view.remembered;
  }
  const std::optional<double> turn =
      turn_along_margin(wanted, view.scan_T_robot, radius_, *nearest, margin_, turning_round);
  if (!turn) {
    return std::nullopt;
  }
  const Command turning{0.0, kMarginTurnGain * *turn};
  return control::limit_command(turning, last_command_, limits_, dt).angular;
}

// `command` without its linear speed where within emergency_time it would touch what the scan sees (the moving
// obstacles where their velocities take them) or the memory keeps, or sweep unseen space.
Command SafetyGuard::emergency_checked(const Command& command, const ObstacleView& view) const {
  const laser::ControlFunction hold = [command](const geometry::Pose2&, double) { return command; };
  const auto contact_with = [&](const laser::PointGroups& points, std::span<const Eigen::Vector2d> velocities) {
    return laser::predict_collision(view.scan_T_robot, hold, footprint_, points, velocities, emergency_).has_value();
  };
  const auto into_unseen = [&] {
    return view.seen_space && sweeps_unseen_space(command, radius_, view.odom_T_scan * view.scan_T_robot,
                                                  *view.seen_space, emergency_.horizon);
  };
  Command safe = command;
  if (contact_with(view.obstacles->clusters(), view.velocities) ||
      (view.remembered && contact_with(*view.remembered, {})) || into_unseen()) {
    safe.linear = 0.0;
  }
  return safe;
}

// `command` slowed by the margins to what the scan sees and to what the memory keeps.
Command SafetyGuard::within_margins(const Command& command, const ObstacleView& view) const {
  Command safe =
      keep_clearance_margin(command, view.scan_T_robot, radius_, view.obstacles->clusters(), margin_, emergency_);
  if (view.remembered) {
    safe = keep_clearance_margin(safe, view.scan_T_robot, radius_, *view.remembered, remembered_margin_, emergency_);
  }
  return safe;
}

// The clusters of moving tracks and their velocities, and a circle of its radius for each moving track the laser
// has lost (coasting: laser::TrackingParams::coast_unseen); the other clusters, still. Once a tick, for every
// command weighed.
void SafetyGuard::gather_moving(const ObstacleView& view) {
  moving_.clear();
  moving_velocities_.clear();
  still_.clear();
  const laser::PointGroups& clusters = view.obstacles->clusters();
  for (std::size_t c = 0; c < view.velocities.size(); ++c) {
    if (!view.velocities[c].isZero()) {
      moving_.add_group(clusters[c]);
      moving_velocities_.push_back(view.velocities[c]);
    } else {
      still_.add_group(clusters[c]);
    }
  }
  if (!view.tracks) {
    return;
  }
  const geometry::Pose2 scan_T_odom = view.odom_T_scan.inverse();
  for (const laser::Track& track : *view.tracks) {
    if (!track.moving || track.cluster) {
      continue;
    }
    const Eigen::Vector2d centre = scan_T_odom * track.filter.position();
    const double radius = std::max(track.radius, kLeastCoastingRadius);
    for (int k = 0; k < kCoastingCirclePoints; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / kCoastingCirclePoints;
      moving_.add_point(centre + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
    }
    moving_.close_group();
    moving_velocities_.push_back(scan_T_odom.rotation() * track.filter.velocity());
  }
}

// `command` slower the sooner, held, it would bring the body within the margin of a moving obstacle where its
// velocity takes it: υ · (t − emergency_time) / (yield_time − emergency_time), none within the emergency time. The
// robot yields to a person crossing its way, who passes; it passes behind.
Command SafetyGuard::yielding(const Command& command, const ObstacleView& view) const {
  if (moving_.empty() || command.linear == 0.0 || !(yield_.horizon > emergency_.horizon)) {
    return command;
  }
  const laser::ControlFunction hold = [command](const geometry::Pose2&, double) { return command; };
  const std::optional<laser::PredictedContact> contact = laser::predict_collision(
      view.scan_T_robot, hold, laser::Footprint::disk(radius_ + margin_.min_clearance), moving_, moving_velocities_,
      yield_);
  if (!contact) {
    return command;
  }
  Command slowed = command;
  slowed.linear *=
      std::clamp((contact->time - emergency_.horizon) / (yield_.horizon - emergency_.horizon), 0.0, 1.0);
  return slowed;
}

// A command the margin slows to under half of the `limited` one's speed: among the turn rates within
// safety.steer_rate of its own that the base reaches this tick, the one whose guarded speed is highest (a wider turn
// only for kSteerGain more), so that a path grazing the margin bends along it (or behind a person it yields to);
// every one is guarded as the command itself.
Command SafetyGuard::steered_along_margin(const Command& limited, const Command& guarded_command, double dt,
                                         const ObstacleView& view) const {
  if (margin_.steer_rate <= 0.0 || std::abs(guarded_command.linear) >= 0.5 * std::abs(limited.linear)) {
    return guarded_command;
  }
  Command best = guarded_command;
  for (int step = 1; step <= kSteerSteps; ++step) {
    for (const double side : {1.0, -1.0}) {
      const double turn = side * margin_.steer_rate * step / kSteerSteps;
      const Command reachable =
          control::limit_command({limited.linear, limited.angular + turn}, last_command_, limits_, dt);
      const Command candidate = yielding(within_margins(emergency_checked(reachable, view), view), view);
      if (std::abs(candidate.linear) > std::abs(best.linear) + kSteerGain * std::abs(limited.linear)) {
        best = candidate;
      }
    }
  }
  return best;
}

Command SafetyGuard::command_to_send(const Command& wanted, double dt, const ObstacleView& view,
                                     bool turning_round) {
  const bool halt = wanted.linear == 0.0 && wanted.angular == 0.0;
  Command command = halt ? wanted : control::limit_command(wanted, last_command_, limits_, dt);
  yielded_ = false;
  if (enabled_ && view.obstacles && view.laser.ok) {
    gather_moving(view);
    if (const std::optional<Command> evasive =
            evasion_.step_aside(wanted, last_command_, view, {still_, moving_, moving_velocities_})) {
      command = control::limit_command(*evasive, last_command_, limits_, dt);
      yielded_ = true;
    } else if (command.linear != 0.0) {
      const Command limited = command;
      const Command checked = emergency_checked(limited, view);
      const Command within = within_margins(checked, view);
      const Command yielded = yielding(within, view);
      yielded_ = std::abs(yielded.linear) < std::abs(within.linear);
      command = steered_along_margin(limited, yielded, dt, view);
      if (command.linear == 0.0) {
        command.angular = turn_out_of_margin(checked, dt, view, turning_round).value_or(command.angular);
      }
    }
  }
  last_command_ = command;
  return command;
}

}  // namespace vsnav::navigation
