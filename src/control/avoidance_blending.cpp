#include "vsnav/control/avoidance_blending.hpp"

#include <algorithm>
#include <cmath>

#include "vsnav/parameter_checks.hpp"

namespace vsnav::control {

SwitchingMode switching_mode_from_name(std::string_view name, const std::string& key_path) {
  if (name == "direct") {
    return SwitchingMode::direct;
  }
  if (name == "smooth") {
    return SwitchingMode::smooth;
  }
  throw ConfigError(key_path, "unknown switching mode '" + std::string(name) + "' (allowed: direct, smooth)");
}

std::string_view name_of(SwitchingMode mode) { return mode == SwitchingMode::direct ? "direct" : "smooth"; }

geometry::UnicycleVelocity blend(const geometry::UnicycleVelocity& goal, const geometry::UnicycleVelocity& avoidance, double lambda) {
  if (!(lambda >= 0.0 && lambda <= 1.0)) {
    throw InputError("blending weight lambda must be in [0, 1] (got " + format_number(lambda) + ")");
  }
  return {(1.0 - lambda) * goal.linear + lambda * avoidance.linear,
          (1.0 - lambda) * goal.angular + lambda * avoidance.angular};
}

bool escape_condition(Circumnavigation direction, double goal_omega, double avoidance_omega) {
  // eq. 2.15
  return direction == Circumnavigation::counter_clockwise ? goal_omega < avoidance_omega
                                                          : goal_omega > avoidance_omega;
}

AvoidanceBlender::AvoidanceBlender(const AvoidanceEnvelopes& envelopes, SwitchingMode mode, double release_step)
    : envelopes_(envelopes), mode_(mode), release_step_(release_step) {
  validate(envelopes_);
  if (!(release_step > 0.0 && release_step <= 1.0)) {
    throw ConfigError("avoidance.release_step",
                      "must be in (0, 1] (got " + format_number(release_step) + ")");
  }
}

double AvoidanceBlender::lambda_before_escape(double distance) const {
  const double d0 = envelopes_.d0;
  const double d_plus = envelopes_.d_plus;
  if (mode_ == SwitchingMode::direct) {
    // eq. 2.13, latched: 1 from the switch (at d₀, or earlier on a predicted entry) until escape
    return direction_ || distance < d0 ? 1.0 : 0.0;
  }
  return std::clamp((d_plus - distance) / (d_plus - d0), 0.0, 1.0);  // eq. 2.14, first two cases and "otherwise"
}

double AvoidanceBlender::lambda_after_escape(double distance) const {
  if (mode_ == SwitchingMode::direct) {
    return 0.0;  // eq. 2.13, third case
  }
  const double d_plus = envelopes_.d_plus;
  return std::clamp((d_plus - distance) / (d_plus - *escape_distance_), 0.0, 1.0);  // eq. 2.14, escape = true
}

AvoidanceBlender::Decision AvoidanceBlender::update(double obstacle_distance, Circumnavigation direction_if_starting,
                                                    double goal_omega, double avoidance_omega,
                                                    bool entry_predicted, bool heading_along) {
  require_finite_argument(obstacle_distance, "obstacle distance");
  require_finite_argument(goal_omega, "goal angular velocity");
  require_finite_argument(avoidance_omega, "avoidance angular velocity");
  if (obstacle_distance < 0.0) {
    throw InputError("obstacle distance |delta_obs| must be >= 0 (got " + format_number(obstacle_distance) +
                     " m)");
  }
  const double entry = mode_ == SwitchingMode::direct ? envelopes_.d0 : envelopes_.d_plus;
  if (direction_ && obstacle_distance >= envelopes_.d_plus) {
    // Outside ξ₊: this obstacle is left behind.
    direction_.reset();
    escape_distance_.reset();
    had_full_control_ = false;
  }
  const bool predicted_switch =
      mode_ == SwitchingMode::direct && entry_predicted && obstacle_distance < envelopes_.d_plus;
  if (!direction_ && (obstacle_distance < entry || predicted_switch)) {
    direction_ = direction_if_starting;
  }
  if (!direction_) {
    last_lambda_ = 0.0;
    return {0.0, false, false, std::nullopt};
  }
  constexpr double arming_lambda = 0.9;  // the avoidance has taken control (see the class comment)
  if (!escape_distance_ && lambda_before_escape(obstacle_distance) >= arming_lambda) {
    had_full_control_ = true;
  }
  if (!escape_distance_ && had_full_control_ && heading_along &&
      escape_condition(*direction_, goal_omega, avoidance_omega)) {
    const double lambda_now = lambda_before_escape(obstacle_distance);
    // d_e keeps λ continuous at the escape instant (the thesis's |δ_obs| when λ = 1).
    escape_distance_ = lambda_now > 0.0 ? envelopes_.d_plus - (envelopes_.d_plus - obstacle_distance) / lambda_now
                                        : obstacle_distance;
  }
  if (escape_distance_ && heading_along && obstacle_distance < *escape_distance_ &&
      !escape_condition(*direction_, goal_omega, avoidance_omega)) {
    // Closer than at escape and the goal task pushes in again: the escape was premature, avoid again.
    escape_distance_.reset();
  }
  double lambda = lambda_before_escape(obstacle_distance);
  if (escape_distance_) {
    lambda = lambda_after_escape(obstacle_distance);
    if (mode_ == SwitchingMode::smooth) {
      lambda = std::min(lambda, std::max(0.0, last_lambda_ - release_step_));
    }
  }
  last_lambda_ = lambda;
  return {lambda, true, escape_distance_.has_value(), direction_};
}

}  // namespace vsnav::control
