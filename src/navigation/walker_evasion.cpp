#include "vsnav/navigation/walker_evasion.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "vsnav/geometry/unicycle_velocity.hpp"
#include "vsnav/navigation/seen_motion.hpp"

namespace vsnav::navigation {

namespace {

// The candidates: these fractions of the base's speed bounds, linear by angular, backwards included.
constexpr std::array<double, 5> kGridFractions = {-1.0, -0.5, 0.0, 0.5, 1.0};

// [m] clearances closer than this are equally good.
constexpr double kClearanceTie = 1e-3;

// The command on the way from `last` to `target` after `time` [s], each speed changing at its acceleration bound.
Command ramped(const Command& target, const Command& last, const control::VelocityLimits& limits, double time) {
  const auto towards = [time](double to, double from, double acceleration) {
    return from + std::clamp(to - from, -acceleration * time, acceleration * time);
  };
  return {towards(target.linear, last.linear, limits.max_linear_acceleration),
          towards(target.angular, last.angular, limits.max_angular_acceleration)};
}

// [m] the least distance from `centre` to the moving obstacles' points, each group moved by its velocity for `time`
// [s].
double least_distance(const Eigen::Vector2d& centre, const SeparatedObstacles& obstacles, double time) {
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t g = 0; g < obstacles.moving.size(); ++g) {
    const Eigen::Vector2d shift = obstacles.velocities[g] * time;
    for (const Eigen::Vector2d& point : obstacles.moving[g]) {
      least = std::min(least, (point + shift - centre).norm());
    }
  }
  return least;
}

// How far `a` is from `b` over the base's speed bounds [1].
double command_distance(const Command& a, const Command& b, const control::VelocityLimits& limits) {
  return std::abs(a.linear - b.linear) / limits.max_linear_speed +
         std::abs(a.angular - b.angular) / limits.max_angular_speed;
}

}  // namespace

WalkerEvasion::WalkerEvasion(const NavigatorConfig& config)
    : limits_(config.robot.limits),
      radius_(config.robot.radius),
      margin_(config.safety.margin.min_clearance),
      evade_time_(config.tracking.evade_time),
      emergency_(config.safety.prediction) {
  emergency_.horizon = config.safety.emergency_time;
}

double WalkerEvasion::least_clearance_to_moving(const Command& target, const Command& last,
                                                const geometry::Pose2& scan_T_robot,
                                                const SeparatedObstacles& obstacles) const {
  const double step = emergency_.control_period;
  const int steps = static_cast<int>(std::ceil(evade_time_ / step));
  geometry::Pose2 pose = scan_T_robot;
  double least = margin_;
  for (int k = 1; k <= steps; ++k) {
    pose = geometry::integrate_unicycle(pose, ramped(target, last, limits_, (k - 1) * step), step);
    least = std::min(least, least_distance(pose.translation(), obstacles, k * step) - radius_);
  }
  return least;
}

// Going from `last` to `target` touches nothing still within the emergency time (of the scan, `still`; of the
// memory) and keeps the leading edge in seen space; the moving obstacles are least_clearance_to_moving's.
bool WalkerEvasion::safe_from_the_still(const Command& target, const Command& last, const ObstacleView& view,
                                        const laser::PointGroups& still) const {
  const laser::ControlFunction control = [&](const geometry::Pose2&, double time) {
    return ramped(target, last, limits_, time);
  };
  const laser::Footprint body = laser::Footprint::disk(radius_);
  if (laser::predict_collision(view.scan_T_robot, control, body, still, emergency_)) {
    return false;
  }
  if (view.remembered && laser::predict_collision(view.scan_T_robot, control, body, *view.remembered, emergency_)) {
    return false;
  }
  return !(view.seen_space && sweeps_unseen_space(target, radius_, view.odom_T_scan * view.scan_T_robot,
                                                  *view.seen_space, emergency_.horizon));
}

std::optional<Command> WalkerEvasion::step_aside(const Command& wanted, const Command& last, const ObstacleView& view,
                                                 const SeparatedObstacles& obstacles) const {
  if (evade_time_ <= 0.0 || obstacles.moving.empty() || !view.obstacles) {
    return std::nullopt;
  }
  const Command stop{0.0, 0.0};
  const double standing = least_clearance_to_moving(stop, last, view.scan_T_robot, obstacles);
  if (standing >= margin_) {
    return std::nullopt;
  }
  std::optional<Command> best;
  double best_clearance = -std::numeric_limits<double>::infinity();
  const auto weigh = [&](const Command& candidate) {
    const double clearance = least_clearance_to_moving(candidate, last, view.scan_T_robot, obstacles);
    const bool better = clearance > best_clearance + kClearanceTie;
    const bool as_good_and_nearer = best && clearance > best_clearance - kClearanceTie &&
                                    command_distance(candidate, wanted, limits_) <
                                        command_distance(*best, wanted, limits_);
    if ((better || as_good_and_nearer) && safe_from_the_still(candidate, last, view, obstacles.still)) {
      best = candidate;
      best_clearance = std::max(best_clearance, clearance);
    }
  };
  weigh({std::clamp(wanted.linear, -limits_.max_linear_speed, limits_.max_linear_speed),
         std::clamp(wanted.angular, -limits_.max_angular_speed, limits_.max_angular_speed)});
  for (const double linear : kGridFractions) {
    for (const double angular : kGridFractions) {
      weigh({linear * limits_.max_linear_speed, angular * limits_.max_angular_speed});
    }
  }
  if (!best || best_clearance <= std::max(standing, 0.0) + kClearanceTie) {
    // Nothing keeps clear of them, or nothing better than stopping: the robot does not drive into a person.
    return std::nullopt;
  }
  return best;
}

}  // namespace vsnav::navigation
