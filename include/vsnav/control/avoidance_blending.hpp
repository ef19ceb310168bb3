#pragma once

// The combination of the goal task with obstacle avoidance (THESIS §5, eqs. 2.12–2.15, after Folio &
// Cadenat): q̇ = (1 − λ) q̇_go + λ q̇_co with λ from the distance to the obstacle and an escape condition.

#include <optional>
#include <string>
#include <string_view>

#include "vsnav/control/obstacle_envelope.hpp"
#include "vsnav/control/unicycle.hpp"

namespace vsnav::control {

enum class SwitchingMode {
  direct,  //!< eq. 2.13: λ jumps between 0 and 1 at d₀, or earlier on a predicted entry into ξ₀
  smooth,  //!< eq. 2.14: λ ramps between d₊ and d₀ (or d_e after escape)
};

/// "direct" or "smooth"; throws ConfigError naming both for anything else.
SwitchingMode switching_mode_from_name(std::string_view name, const std::string& key_path = "switching");
std::string_view name_of(SwitchingMode mode);

/// q̇ = (1 − λ) q̇_go + λ q̇_co (eq. 2.12). Throws InputError unless λ ∈ [0, 1].
geometry::UnicycleVelocity blend(const geometry::UnicycleVelocity& goal, const geometry::UnicycleVelocity& avoidance, double lambda);

/// Eq. 2.15: the goal task no longer pushes the robot into the obstacle. Going round counter-clockwise
/// (obstacle on the left) the goal task must turn right of the avoidance (ω_go < ω_co); clockwise, left.
bool escape_condition(Circumnavigation direction, double goal_omega, double avoidance_omega);

/// λ of eqs. 2.13/2.14 over time. State is real here: whether avoidance is under way, which way round
/// (chosen once, kept until the obstacle is left), whether the escape condition has been met and the
/// distance d_e captured then.
///
/// Escape is only looked for once the avoidance has taken control (λ ≥ 0.9 once: the robot is at ξ₀, which it
/// follows at λ ≈ 0.999 with smooth switching): at the edge of ξ₊ both angular velocities are near zero and
/// eq. 2.15 would otherwise "escape" on noise before the avoidance has done anything. A robot that only grazes
/// the ramp zone is released by the distance alone.
///
/// Re-arming (a project choice): after escape, if the robot is closer to the obstacle than it was at escape
/// (|δ_obs| < d_e) and the goal task pushes into it again (eq. 2.15 no longer holds), the escape is cancelled
/// and λ follows eq. 2.13/2.14 as before escape — a jump back to λ = 1 inside ξ₀, safety before smoothness:
/// otherwise direct switching leaves the robot to a goal task that drives it into the obstacle.
///
/// d_e: the thesis defines it as |δ_obs| when escape becomes true, which keeps λ continuous when that
/// happens inside ξ₀ (λ = 1). Escape may also happen between ξ₀ and ξ₊; there d_e is chosen so that λ is
/// continuous all the same, d_e = d₊ − (d₊ − |δ_obs|)/λ (the thesis value whenever λ = 1), so λ never jumps
/// at escape with smooth switching. Avoidance ends (and a new obstacle may start a new one) once the robot
/// is outside ξ₊ again.
///
/// Release after escape (smooth switching; a project choice, docs/control.md): eq. 2.14 alone lowers λ only
/// as the robot moves away from the obstacle, but with λ near 1 the envelope controller keeps it on ξ₀, so
/// the robot can go on circling an obstacle it has escaped. After escape λ is therefore also bounded by a ramp, λ_k ≤ λ_{k−1} − `release_step`, which hands the
/// robot back to the goal task within 1/release_step updates and never faster than that.
class AvoidanceBlender {
 public:
  /// Throws ConfigError for invalid envelopes or a release_step outside (0, 1].
  AvoidanceBlender(const AvoidanceEnvelopes& envelopes, SwitchingMode mode, double release_step = 0.02);

  /// What one sampling instant decided.
  struct Decision {
    double lambda = 0.0;            //!< [1] weight of the avoidance command, ∈ [0, 1]
    bool avoiding = false;          //!< an avoidance is under way (entered the danger zone, not yet left it)
    bool escaped = false;           //!< the escape condition has been met during this avoidance
    std::optional<Circumnavigation> direction;  //!< the way round of the avoidance under way
  };

  /// Starts avoidance if the robot has just entered the danger zone (|δ_obs| < d₊ for smooth switching,
  /// < d₀ for direct), using `direction_if_starting` as the way round (kept until the end); then updates
  /// the escape condition from the two tasks' angular velocities [rad/s] and returns λ.
  /// `obstacle_distance` [m] is |δ_obs| (≥ 0).
  ///
  /// Predictive direct switching (an extension, docs/control.md): `entry_predicted` says that the motion
  /// prediction (THESIS §4 step 4) finds the robot inside ξ₀ if the switch waited one more step. With direct
  /// switching it starts the avoidance already within ξ₊ (|δ_obs| < d₊), and λ is then 1 from the switch
  /// until escape, wherever the robot is — still a direct switch, λ ∈ {0, 1}, only timed so that the turn
  /// the limits allow ends on ξ₀ instead of inside it. Smooth switching ignores it.
  ///
  /// `heading_along`: the robot heads along the way round (|α| < π/2 on ξ₀). Facing the other way (an avoidance
  /// just turned round, the obstacle still on the side it was) eq. 2.15's two sides are swapped: escape is neither
  /// looked for nor cancelled until the robot has turned.
  Decision update(double obstacle_distance, Circumnavigation direction_if_starting, double goal_omega,
                  double avoidance_omega, bool entry_predicted = false, bool heading_along = true);

  /// The way round of the avoidance under way, if any.
  std::optional<Circumnavigation> direction() const { return direction_; }
  /// The distance captured at escape [m], if escape happened.
  std::optional<double> escape_distance() const { return escape_distance_; }
  /// [1] λ of the last update.
  double lambda() const { return last_lambda_; }

 private:
  double lambda_before_escape(double distance) const;
  double lambda_after_escape(double distance) const;

  AvoidanceEnvelopes envelopes_;
  SwitchingMode mode_;
  std::optional<Circumnavigation> direction_;
  double release_step_;
  bool had_full_control_ = false;
  std::optional<double> escape_distance_;
  double last_lambda_ = 0.0;
};

}  // namespace vsnav::control
