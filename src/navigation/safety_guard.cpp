#include "vsnav/navigation/safety_guard.hpp"

#include <cmath>
#include <optional>

#include "vsnav/control/unicycle.hpp"
#include "vsnav/navigation/clearance_margin.hpp"
#include "vsnav/navigation/seen_motion.hpp"

namespace vsnav::navigation {

namespace {

// [1/s] the turn rate out of the margin per radian of heading to turn.
constexpr double kMarginTurnGain = 2.0;

laser::CollisionPredictionParams emergency_prediction(const SafetyParams& safety) {
  laser::CollisionPredictionParams emergency = safety.prediction;
  emergency.horizon = safety.emergency_time;
  return emergency;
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
      remembered_margin_(remembered_points_margin(config.safety)) {}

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

Command SafetyGuard::command_to_send(const Command& wanted, double dt, const ObstacleView& view,
                                     bool turning_round) {
  const bool halt = wanted.linear == 0.0 && wanted.angular == 0.0;
  Command command = halt ? wanted : control::limit_command(wanted, last_command_, limits_, dt);
  if (enabled_ && view.obstacles && view.laser.ok && command.linear != 0.0) {
    const laser::ControlFunction hold = [command](const geometry::Pose2&, double) { return command; };
    const auto contact_with = [&](const laser::PointGroups& points) {
      return laser::predict_collision(view.scan_T_robot, hold, footprint_, points, emergency_).has_value();
    };
    const auto into_unseen = [&] {
      return view.seen_space && sweeps_unseen_space(command, radius_, view.odom_T_scan * view.scan_T_robot,
                                                    *view.seen_space, emergency_.horizon);
    };
    if (contact_with(view.obstacles->clusters()) || (view.remembered && contact_with(*view.remembered)) ||
        into_unseen()) {
      command.linear = 0.0;
    }
    const Command limited = command;
    command = keep_clearance_margin(command, view.scan_T_robot, radius_, view.obstacles->clusters(), margin_,
                                    emergency_);
    if (view.remembered) {
      command = keep_clearance_margin(command, view.scan_T_robot, radius_, *view.remembered, remembered_margin_,
                                      emergency_);
    }
    if (command.linear == 0.0) {
      command.angular = turn_out_of_margin(limited, dt, view, turning_round).value_or(command.angular);
    }
  }
  last_command_ = command;
  return command;
}

}  // namespace vsnav::navigation
