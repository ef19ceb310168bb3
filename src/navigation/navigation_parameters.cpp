#include "vsnav/navigation/navigation_parameters.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "vsnav/control/control_parameters.hpp"
#include "vsnav/laser/laser_parameters.hpp"
#include "vsnav/vision/vision_parameters.hpp"

namespace vsnav::navigation {

namespace {

std::string known_laws() {
  std::string known;
  for (const std::string& law : control::servo_law_names()) {
    known += (known.empty() ? "" : ", ") + law;
  }
  return known + ", " + std::string(kSwitchingLawName);
}

void require_known_law(const std::string& law, std::string_view root) {
  const std::vector<std::string>& laws = control::servo_law_names();
  if (std::find(laws.begin(), laws.end(), law) == laws.end() && law != kSwitchingLawName) {
    throw ConfigError(join_key(root, "servo.law"), "unknown servo law '" + law + "' (known: " + known_laws() + ")");
  }
}

}  // namespace

const ParameterTable<TargetMemoryParams>& target_memory_parameters() {
  static const auto table =
      ParameterTable<TargetMemoryParams>()
          .flag(
              "loss_handling", [](auto& p) -> auto& { return p.loss_handling; },
              "estimate the target while it is lost (false: the no-loss-handling method)")
          .choice(
              "model", [](auto& p) -> auto& { return p.model; }, target_model_from_name,
              [](TargetModel model) { return to_string(model); }, "unknown-plane or known-target",
              "decompose H with d* from odometry (THESIS §7), or PnP on the poster's known size")
          .number(
              "initial_plane_distance", [](auto& p) -> auto& { return p.initial_plane_distance; }, Range::positive(),
              "m", "d* until odometry has measured it")
          .number(
              "min_baseline", [](auto& p) -> auto& { return p.min_baseline; }, Range::positive(), "m",
              "camera travel between the two views of a pair that measures d*")
          .number(
              "max_baseline", [](auto& p) -> auto& { return p.max_baseline; }, Range::positive(), "m",
              "> min_baseline: a longer pair restarts from the newer view (odometry drift)")
          .whole(
              "plane_distance_pairs", [](auto& p) -> auto& { return p.plane_distance_pairs; }, Range::closed(1, 1000),
              "d* is the median of the latest this many pairs")
          .number(
              "goal_filter_gain", [](auto& p) -> auto& { return p.goal_filter_gain; }, Range::left_open(0.0, 1.0), "1",
              "weight of each tracked view in the goal's pose in the odometry frame (1: no averaging)")
          .number(
              "trusted_view_shift", [](auto& p) -> auto& { return p.trusted_view_shift; }, Range::positive(), "px",
              "mean corner shift from the reference at which a view alone weighs one half in the goal's average")
          .rule([](const TargetMemoryParams& p, std::string_view root) {
            if (!(p.max_baseline > p.min_baseline)) {
              throw ConfigError(join_key(root, "max_baseline"),
                                "must exceed min_baseline = " + format_number(p.min_baseline) + " m (got " +
                                    format_number(p.max_baseline) + ")");
            }
          });
  return table;
}

const ParameterTable<BehaviorParams>& behavior_parameters() {
  static const auto table =
      ParameterTable<BehaviorParams>()
          .number(
              "search_timeout", [](auto& p) -> auto& { return p.search_timeout; }, Range::positive(), "s",
              "searching this long without seeing the target fails the mission")
          .number(
              "lost_timeout", [](auto& p) -> auto& { return p.lost_timeout; }, Range::positive(), "s",
              "the target unseen this long after it was seen fails the mission");
  return table;
}

const ParameterTable<RouteParams>& route_parameters() {
  static const auto table =
      ParameterTable<RouteParams>()
          .number(
              "pass_tolerance", [](auto& p) -> auto& { return p.pass_tolerance; }, Range::positive(), "m",
              "an intermediate key view is passed when the robot's estimated distance to its pose falls below this")
          .number(
              "blend_time", [](auto& p) -> auto& { return p.blend_time; }, Range::positive(), "s",
              "after a switch the command sent before it fades linearly into the new leg's over this")
          .number(
              "pass_speed", [](auto& p) -> auto& { return p.pass_speed; }, Range::non_negative(), "m/s",
              "towards an intermediate key view the robot moves at least this · (1 + cos β) / 2, β its bearing")
          .number(
              "look_period", [](auto& p) -> auto& { return p.look_period; }, Range::non_negative(), "s",
              "the next landmark, expected in view but not found yet, is looked for at most this often")
          .flag(
              "dock_at_each_key", [](auto& p) -> auto& { return p.dock_at_each_key; },
              "every key view is docked at as the last one is, and the next leg begins from there (the naive chain)");
  return table;
}

const ParameterTable<TeachParams>& teach_parameters() {
  static const auto table =
      ParameterTable<TeachParams>()
          .number(
              "area_growth", [](auto& p) -> auto& { return p.area_growth; }, Range::left_open(1.0, 1000.0), "1",
              "a landmark's image grown to this many times its area at its previous key view gives a new key view")
          .number(
              "border_margin_px", [](auto& p) -> auto& { return p.border_margin_px; }, Range::non_negative(), "px",
              "a landmark with a corner closer to the image's border is about to leave the view")
          .number(
              "min_area_px", [](auto& p) -> auto& { return p.min_area_px; }, Range::positive(), "px²",
              "a landmark's image smaller than this is not used for a key view")
          .number(
              "switch_ratio", [](auto& p) -> auto& { return p.switch_ratio; }, Range::at_least(1.0), "1",
              "another landmark becomes the current one when it is this many times larger")
          .whole(
              "look_every", [](auto& p) -> auto& { return p.look_every; }, Range::at_least(1.0),
              "images between two looks for the landmarks (the last image is always looked at)")
          .number(
              "min_spacing_m", [](auto& p) -> auto& { return p.min_spacing_m; }, Range::non_negative(), "m",
              "a key view taught closer than this to the previous one replaces it; one this close to the start is left out")
          .whole(
              "landmark_image_size_px", [](auto& p) -> auto& { return p.landmark_image_size_px; },
              Range::at_least(32.0), "a landmark's picture is scaled down to at most this on its longer side");
  return table;
}

const ParameterTable<StereoMotionParams>& stereo_motion_parameters() {
  static const auto table =
      ParameterTable<StereoMotionParams>()
          .include(
              "", [](auto& p) -> auto& { return p.odometry; }, vision::stereo_odometry_parameters())
          .number(
              "max_vertical_step", [](auto& p) -> auto& { return p.max_vertical_step; }, Range::positive(), "m",
              "a step between two pairs that leaves the floor by more is refused (the wheels' instead)")
          .number(
              "max_tilt_step", [](auto& p) -> auto& { return p.max_tilt_step; }, Range::positive(), "rad",
              "… and so is one that rolls or pitches by more (2°)")
          .number(
              "max_wheel_disagreement", [](auto& p) -> auto& { return p.max_wheel_disagreement; }, Range::positive(),
              "m", "… or whose translation differs from the wheels' by more")
          .number(
              "max_wheel_disagreement_angle", [](auto& p) -> auto& { return p.max_wheel_disagreement_angle; },
              Range::positive(), "rad", "… or whose heading change differs from the wheels' by more (6°)");
  return table;
}

const ParameterTable<NavigatorConfig>& navigator_parameters() {
  static const auto table =
      ParameterTable<NavigatorConfig>()
          .choice(
              "motion", [](auto& c) -> auto& { return c.motion; }, motion_source_from_name,
              [](MotionSource source) { return to_string(source); }, "odometry or stereo",
              "the motion estimate: the wheels, or stereo visual odometry (the wheels where it fails)")
          .number(
              "robot.radius", [](auto& c) -> auto& { return c.robot.radius; }, Range::positive(), "m",
              "the footprint of collision prediction (a mission copies its scenario's)")
          .include(
              "robot.limits", [](auto& c) -> auto& { return c.robot.limits; }, control::velocity_limits_parameters())
          .name(
              "servo.law", [](auto& c) -> auto& { return c.servo.law; }, known_laws(), "the goal task's servo law")
          .include(
              "servo", [](auto& c) -> auto& { return c.servo.law_params; }, control::servo_law_parameters())
          .include(
              "servo.final_approach", [](auto& c) -> auto& { return c.servo.final_approach; },
              control::final_approach_parameters())
          .choice(
              "servo.features", [](auto& c) -> auto& { return c.servo.features; }, feature_model_from_name,
              [](FeatureModel model) { return to_string(model); }, "perspective or spherical",
              "image points, or bearings on the unit sphere (THESIS §8; needs a spherical law)")
          .include(
              "servo.switching", [](auto& c) -> auto& { return c.servo.switching; },
              control::spherical_switching_parameters())
          .number(
              "servo.switching_replan_offset", [](auto& c) -> auto& { return c.servo.switching_replan_offset; },
              Range::positive(), "m",
              "sibvs-switching plans again when step 4 ends further than this beside the goal axis")
          .number(
              "servo.switching_replan_distance", [](auto& c) -> auto& { return c.servo.switching_replan_distance; },
              Range::positive(), "m", "… within this distance of the goal along the axis")
          .include(
              "heading", [](auto& c) -> auto& { return c.heading; }, control::heading_controller_parameters())
          .flag(
              "avoidance.enabled", [](auto& c) -> auto& { return c.avoidance.enabled; },
              "false: visual servoing alone (the no-avoidance method)")
          .choice(
              "avoidance.method", [](auto& c) -> auto& { return c.avoidance.method; }, avoidance_method_from_name,
              [](AvoidanceMethod method) { return to_string(method); }, "path-following or potential-field",
              "envelope following (eq. 2.11) or the repulsive potential (eqs. 2.16–2.19)")
          .include(
              "avoidance", [](auto& c) -> auto& { return c.avoidance.envelopes; },
              control::avoidance_envelope_parameters())
          .choice(
              "avoidance.switching", [](auto& c) -> auto& { return c.avoidance.switching; },
              control::switching_mode_from_name, [](control::SwitchingMode mode) { return control::to_string(mode); },
              "smooth or direct", "λ between the two tasks (eq. 2.14), or 0/1 (eq. 2.13)")
          .number(
              "avoidance.release_step", [](auto& c) -> auto& { return c.avoidance.release_step; },
              Range::left_open(0.0, 1.0), "1", "λ's decrease per tick after escape")
          .number(
              "avoidance.linear_velocity", [](auto& c) -> auto& { return c.avoidance.linear_velocity; },
              Range::positive(), "m/s", "υ along the envelope")
          .number(
              "avoidance.envelope_gain", [](auto& c) -> auto& { return c.avoidance.envelope_gains.k; },
              Range::positive(), "1/m", "k of eq. 2.11 on ξ₀")
          .choice(
              "avoidance.deactivation", [](auto& c) -> auto& { return c.avoidance.deactivation; },
              deactivation_rule_from_name, [](DeactivationRule rule) { return to_string(rule); },
              "escape or straight-line",
              "how an avoidance ends: the escape condition (eq. 2.15), or THESIS §7's virtual line")
          .number(
              "avoidance.line_gain", [](auto& c) -> auto& { return c.avoidance.line_gains.k; }, Range::positive(),
              "1/m", "k of the virtual line-following law of the straight-line rule")
          .number(
              "avoidance.blocked_timeout", [](auto& c) -> auto& { return c.avoidance.blocked_timeout; },
              Range::positive(), "s",
              "an avoidance with under 0.15 m of progress in this long goes round the other way")
          .number(
              "avoidance.margin_slide_band", [](auto& c) -> auto& { return c.avoidance.margin_slide_band; },
              Range::non_negative(), "m",
              "on a narrow passage's middle line, within this of the margin, the law's turn into the nearest point "
              "becomes a turn along it (0: never)")
          .include(
              "avoidance.potential_field", [](auto& c) -> auto& { return c.avoidance.potential_field; },
              control::potential_field_parameters())
          .include(
              "laser", [](auto& c) -> auto& { return c.laser; }, laser::obstacle_model_parameters())
          .number(
              "safety.laser_timeout", [](auto& c) -> auto& { return c.safety.laser_timeout; }, Range::positive(), "s",
              "no scan newer than this: safe-stop (3.5 periods of a 10 Hz laser)")
          .whole(
              "safety.frozen_scans", [](auto& c) -> auto& { return c.safety.frozen_scans; }, Range::closed(2, 1000),
              "this many scans in a row with the same ranges while the robot moves are a frozen driver: safe-stop")
          .include(
              "safety.prediction", [](auto& c) -> auto& { return c.safety.prediction; },
              laser::collision_prediction_parameters())
          .number(
              "safety.prediction_margin", [](auto& c) -> auto& { return c.safety.prediction_margin; },
              Range::closed(0.0, 1.0), "m", "motion prediction grows the footprint by this much")
          .number(
              "safety.emergency_time", [](auto& c) -> auto& { return c.safety.emergency_time; }, Range::positive(), "s",
              "a contact predicted sooner under the command about to be sent takes away its forward speed")
          .number(
              "safety.min_clearance", [](auto& c) -> auto& { return c.safety.margin.min_clearance; },
              Range::closed(0.0, 1.0), "m", "the gap kept between the robot's body and every obstacle point")
          .number(
              "safety.slowdown_time", [](auto& c) -> auto& { return c.safety.margin.slowdown_time; },
              Range::positive(), "s",
              "the linear speed falls in proportion from this long before the margin is reached to 0 at it")
          .number(
              "safety.steer_rate", [](auto& c) -> auto& { return c.safety.margin.steer_rate; },
              Range::non_negative(), "rad/s",
              "a command the margin slows to under half its speed is turned by up to this to keep the most speed")
          .include(
              "safety.memory", [](auto& c) -> auto& { return c.safety.memory; },
              laser::local_obstacle_memory_parameters())
          .include(
              "safety.seen_space", [](auto& c) -> auto& { return c.safety.seen_space; },
              laser::seen_space_parameters())
          .flag(
              "tracking.enabled", [](auto& c) -> auto& { return c.tracking.enabled; },
              "track small obstacles over scans and predict the moving ones along their velocities")
          .include(
              "tracking", [](auto& c) -> auto& { return c.tracking.tracker; }, laser::tracking_parameters())
          .number(
              "tracking.yield_time", [](auto& c) -> auto& { return c.tracking.yield_time; }, Range::positive(), "s",
              "a moving obstacle met sooner than this under the command slows the robot in proportion: it yields")
          .number(
              "tracking.evade_time", [](auto& c) -> auto& { return c.tracking.evade_time; }, Range::non_negative(),
              "s", "a moving obstacle that would come within the margin of the robot stopped sooner steps it aside")
          .number(
              "tracking.goal_wait", [](auto& c) -> auto& { return c.tracking.goal_wait; }, Range::positive(), "s",
              "the robot near its goal waits this long for someone standing on it, then the mission fails")
          .include(
              "tracker", [](auto& c) -> auto& { return c.tracker; }, vision::landmark_tracker_parameters())
          .include(
              "memory", [](auto& c) -> auto& { return c.memory; }, target_memory_parameters())
          .include(
              "behavior", [](auto& c) -> auto& { return c.behavior; }, behavior_parameters())
          .number(
              "search.turn_rate", [](auto& c) -> auto& { return c.search.turn_rate; }, Range::positive(), "rad/s",
              "the search's turn in place")
          .include(
              "stereo", [](auto& c) -> auto& { return c.stereo; }, stereo_motion_parameters())
          .include(
              "route", [](auto& c) -> auto& { return c.route; }, route_parameters())
          .include(
              "teach", [](auto& c) -> auto& { return c.teach; }, teach_parameters())
          .rule([](const NavigatorConfig& c, std::string_view root) {
            if (c.safety.seen_space.max_age > c.safety.memory.max_age) {
              throw ConfigError(join_key(root, "safety.seen_space.max_age"),
                                "must not exceed safety.memory.max_age = " + format_number(c.safety.memory.max_age) +
                                    " s: space looked at whose obstacles are forgotten would count as free (got " +
                                    format_number(c.safety.seen_space.max_age) + ")");
            }
            if (c.robot.radius >= c.avoidance.envelopes.d0) {
              throw ConfigError(join_key(root, "avoidance.d0"),
                                "must exceed the robot's radius " + format_number(c.robot.radius) + " m (got " +
                                    format_number(c.avoidance.envelopes.d0) +
                                    "), or following the envelope ξ₀ would touch the obstacle");
            }
            require_known_law(c.servo.law, root);
            validate_spherical_servo(c.servo.law, c.servo.features, join_key(root, "servo"));
          });
  return table;
}

}  // namespace vsnav::navigation
