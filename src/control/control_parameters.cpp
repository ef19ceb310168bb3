#include "vsnav/control/control_parameters.hpp"

#include <string>

#include "vsnav/geometry/angle.hpp"

namespace vsnav::control {

namespace {

LinearVelocityMode linear_velocity_mode_from_name(const std::string& name, const std::string& key_path) {
  if (name == "constant") {
    return LinearVelocityMode::constant;
  }
  if (name == "profile") {
    return LinearVelocityMode::profile;
  }
  throw ConfigError(key_path, "must be constant or profile (got '" + name + "')");
}

std::string_view to_name(LinearVelocityMode mode) {
  return mode == LinearVelocityMode::constant ? "constant" : "profile";
}

}  // namespace

std::string_view to_string(SwitchingMode mode) { return mode == SwitchingMode::smooth ? "smooth" : "direct"; }

const ParameterTable<VelocityLimits>& velocity_limits_parameters() {
  static const auto table =
      ParameterTable<VelocityLimits>()
          .number(
              "max_linear_speed", [](auto& p) -> auto& { return p.max_linear_speed; }, Range::positive(), "m/s",
              "|υ| the base accepts")
          .number(
              "max_angular_speed", [](auto& p) -> auto& { return p.max_angular_speed; }, Range::positive(), "rad/s",
              "|ω| the base accepts")
          .number(
              "max_linear_acceleration", [](auto& p) -> auto& { return p.max_linear_acceleration; }, Range::positive(),
              "m/s²", "|υ̇| the base accepts")
          .number(
              "max_angular_acceleration", [](auto& p) -> auto& { return p.max_angular_acceleration; },
              Range::positive(), "rad/s²", "|ω̇| the base accepts");
  return table;
}

const ParameterTable<ServoLawParams>& servo_law_parameters() {
  static const auto table =
      ParameterTable<ServoLawParams>()
          .number(
              "gain", [](auto& p) -> auto& { return p.gain; }, Range::positive(), "1/s",
              "λ of the error's decay ė = −λ e (§6)")
          .choice(
              "linear_velocity_mode", [](auto& p) -> auto& { return p.linear_velocity_mode; },
              linear_velocity_mode_from_name, to_name, "constant or profile",
              "image-based laws: υ constant, or υ·tanh(‖s − s*‖ / profile_error_scale)")
          .number(
              "linear_velocity", [](auto& p) -> auto& { return p.linear_velocity; }, Range::positive(), "m/s",
              "υ of the image-based laws (constant) or its maximum (profile)")
          .number(
              "profile_error_scale", [](auto& p) -> auto& { return p.profile_error_scale; }, Range::positive(), "1",
              "‖s − s*‖ (normalized image units) at which the profile gives tanh(1)·υ")
          .number(
              "uniform_depth", [](auto& p) -> auto& { return p.uniform_depth; }, Range::positive(), "m",
              "the depth IJPU and IJCU assume for every point")
          .number(
              "max_linear_velocity", [](auto& p) -> auto& { return p.max_linear_velocity; }, Range::positive(), "m/s",
              "bound on |υ| of the pose-based laws")
          .number(
              "max_angular_velocity", [](auto& p) -> auto& { return p.max_angular_velocity; }, Range::positive(),
              "rad/s", "bound on |ω| of the pose-based laws")
          .number(
              "goal.distance_gain", [](auto& p) -> auto& { return p.goal.distance_gain; }, Range::positive(), "1/s",
              "γ of the goal-reaching law's υ = γ e cos α")
          .number(
              "goal.bearing_gain", [](auto& p) -> auto& { return p.goal.bearing_gain; }, Range::positive(), "1/s",
              "k, the weight of the bearing α in ω")
          .number(
              "goal.heading_weight", [](auto& p) -> auto& { return p.goal.heading_weight; }, Range::positive(), "1",
              "h, the weight of the final-heading term θ in ω")
          .number(
              "goal.position_tolerance", [](auto& p) -> auto& { return p.goal.position_tolerance; }, Range::positive(),
              "m", "the goal is reached with the position error below this …")
          .number(
              "goal.heading_tolerance", [](auto& p) -> auto& { return p.goal.heading_tolerance; }, Range::positive(),
              "rad", "… and the heading error below this (≈ 0.3°)")
          .number(
              "spherical.lambda_theta", [](auto& p) -> auto& { return p.spherical.lambda_theta; }, Range::positive(),
              "1/s", "λ_θ of the scaled-error spherical law (§8, law b)")
          .number(
              "spherical.lambda_phi", [](auto& p) -> auto& { return p.spherical.lambda_phi; }, Range::positive(), "1/s",
              "λ_φ of the scaled-error spherical law")
          .number(
              "spherical.lambda_linear", [](auto& p) -> auto& { return p.spherical.lambda_linear; }, Range::positive(),
              "1/s", "λ_υ of the scaled-velocity spherical law (§8, law c)")
          .number(
              "spherical.lambda_angular", [](auto& p) -> auto& { return p.spherical.lambda_angular; },
              Range::positive(), "1/s", "λ_ω of the scaled-velocity spherical law");
  return table;
}

const ParameterTable<SphericalSwitchingParams>& spherical_switching_parameters() {
  static const auto table =
      ParameterTable<SphericalSwitchingParams>()
          .number(
              "rotation_gain", [](auto& p) -> auto& { return p.rotation_gain; }, Range::positive(), "1/s",
              "λ of the pure rotations (eq. 3.46) and of ω in step 4")
          .number(
              "translation_gain", [](auto& p) -> auto& { return p.translation_gain; }, Range::positive(), "1/s",
              "λ of the straight lines (eq. 3.48)")
          .number(
              "skip_cone", [](auto& p) -> auto& { return p.skip_cone; }, Range::right_open(0.0, 0.5 * geometry::pi),
              "rad", "σ (0.1°): steps 1–2 are skipped within this cone behind the goal")
          .number(
              "heading_tolerance", [](auto& p) -> auto& { return p.heading_tolerance; }, Range::positive(), "rad",
              "steps 1 and 3 end below this heading error")
          .number(
              "axis_tolerance", [](auto& p) -> auto& { return p.axis_tolerance; }, Range::positive(), "m",
              "step 2 ends with the robot's centre this close to the goal axis")
          .number(
              "goal_tolerance", [](auto& p) -> auto& { return p.goal_tolerance; }, Range::positive(), "rad",
              "step 4 ends when ‖e‖ of the virtual features is below this")
          .number(
              "max_linear_velocity", [](auto& p) -> auto& { return p.max_linear_velocity; }, Range::positive(), "m/s",
              "bound on |υ|")
          .number(
              "max_angular_velocity", [](auto& p) -> auto& { return p.max_angular_velocity; }, Range::positive(),
              "rad/s", "bound on |ω|");
  return table;
}

const ParameterTable<FinalApproachParams>& final_approach_parameters() {
  static const auto table =
      ParameterTable<FinalApproachParams>()
          .number(
              "staging_distance", [](auto& p) -> auto& { return p.staging_distance; }, Range::positive(), "m",
              "the goal-reaching law drives to a staging pose this far behind the goal on its axis …")
          .number(
              "staging_radius", [](auto& p) -> auto& { return p.staging_radius; }, Range::positive(), "m",
              "… and the final approach takes over this close to it, or to the axis between it and the goal")
          .number(
              "lateral_length", [](auto& p) -> auto& { return p.lateral_length; }, Range::positive(), "m",
              "L: the offset from the goal's axis decays as e^(−d/L) over the distance d driven along it")
          .number(
              "max_approach_angle", [](auto& p) -> auto& { return p.max_approach_angle; },
              Range::open(0.0, 1.5707963267948966), "rad", "bound on the heading off the goal's axis (≈ 20°)")
          .number(
              "heading_gain", [](auto& p) -> auto& { return p.heading_gain; }, Range::positive(), "1/s",
              "k of ω = −k (θ − θ_ref)")
          .number(
              "speed_gain", [](auto& p) -> auto& { return p.speed_gain; }, Range::positive(), "1/s",
              "γ of υ = γ·x towards the goal, x the distance to it along the axis …")
          .number(
              "min_speed", [](auto& p) -> auto& { return p.min_speed; }, Range::positive(), "m/s",
              "… at least this until the last centimetre")
          .number(
              "back_off_speed", [](auto& p) -> auto& { return p.back_off_speed; }, Range::positive(), "m/s",
              "the speed backing away from the goal to have room to remove an offset to the side")
          .whole(
              "max_back_offs", [](auto& p) -> auto& { return p.max_back_offs; }, Range::at_least(1),
              "back-offs before the approach gives up (one under 3/4 of the last one's offset to the side is not counted)")
          .number(
              "timeout", [](auto& p) -> auto& { return p.timeout; }, Range::positive(), "s",
              "the approach gives up (the mission fails saying so) when it has driven this long without arriving")
          .number(
              "prediction_margin", [](auto& p) -> auto& { return p.prediction_margin; }, Range::non_negative(), "m",
              "motion prediction grows the body by this (at most safety.prediction_margin) while the robot docks (within staging_distance + 2 staging_radius of the goal, or the approach driving): the guard's margin keeps it clear of a wall beside the goal");
  return table;
}

const ParameterTable<HeadingControllerParams>& heading_controller_parameters() {
  static const auto table =
      ParameterTable<HeadingControllerParams>()
          .number(
              "gain", [](auto& p) -> auto& { return p.gain; }, Range::positive(), "1/s",
              "λ_h of the re-acquisition turn ω_h = −λ_h Δθ (eqs. 3.27–3.29)")
          .number(
              "termination_threshold", [](auto& p) -> auto& { return p.termination_threshold; }, Range::positive(), "1",
              "thr_HC: the turn ends with |x_mc| (normalized image) below this (≈ 1.1°)")
          .number(
              "forward_speed", [](auto& p) -> auto& { return p.forward_speed; }, Range::non_negative(), "m/s",
              "υ_h = forward_speed · (1 + cos Δθ) / 2, at most λ_h r / 2: the turn drives an arc, tighter the farther the target is behind, slower the sooner it meets an obstacle (0: on the spot, as the thesis)");
  return table;
}

const ParameterTable<AvoidanceEnvelopes>& avoidance_envelope_parameters() {
  static const auto table =
      ParameterTable<AvoidanceEnvelopes>()
          .number(
              "d0", [](auto& p) -> auto& { return p.d0; }, Range::positive(), "m",
              "d₀: the envelope ξ₀ followed round an obstacle (eq. 2.10)")
          .number(
              "d_plus", [](auto& p) -> auto& { return p.d_plus; }, Range::positive(), "m",
              "d₊ > d₀: inside the envelope ξ₊ an obstacle is dangerous, λ > 0 (eq. 2.14)")
          .rule([](const AvoidanceEnvelopes& p, std::string_view root) {
            if (p.d_plus <= p.d0) {
              throw ConfigError(join_key(root, "d_plus"),
                                "must be > d0 = " + format_number(p.d0) + " m (got " + format_number(p.d_plus) + ")");
            }
          });
  return table;
}

const ParameterTable<PathFollowingGains>& path_following_parameters() {
  static const auto table = ParameterTable<PathFollowingGains>().number(
      "k", [](auto& p) -> auto& { return p.k; }, Range::positive(), "1/m",
      "k of eq. 2.11: how hard the lateral distance δ is corrected");
  return table;
}

const ParameterTable<PotentialFieldGains>& potential_field_parameters() {
  static const auto table =
      ParameterTable<PotentialFieldGains>()
          .number(
              "k1", [](auto& p) -> auto& { return p.k1; }, Range::positive(), "m³",
              "gain of the (1/δ − 1/d₊)² term of U (eq. 2.16)")
          .number(
              "k2", [](auto& p) -> auto& { return p.k2; }, Range::positive(), "1/m", "gain of the (δ − d₊)² term of U")
          .number(
              "k_linear", [](auto& p) -> auto& { return p.k_linear; }, Range::positive(), "m/s",
              "k_υ per unit of force (eq. 2.18)")
          .number(
              "k_angular", [](auto& p) -> auto& { return p.k_angular; }, Range::positive(), "m/s",
              "k_ω per unit of force: ω = k_ω/D_x F sin β")
          .number(
              "control_point_offset", [](auto& p) -> auto& { return p.control_point_offset; }, Range::positive(), "m",
              "D_x: the controlled point's distance ahead of the wheel axis");
  return table;
}

}  // namespace vsnav::control
