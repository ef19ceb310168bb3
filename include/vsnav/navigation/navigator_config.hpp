#pragma once

// Every parameter of the navigator, grouped per part, with the control, laser and vision modules' own
// parameter structs where those parts live there. Read from a scenario's `navigator:` section, from a file of
// the same map (`--config FILE`), or set key by key (`--set avoidance.d0=0.7`); every value is validated with
// its range and every error names its key path (`navigator.avoidance.d0: …`).

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "vsnav/control/avoidance_blending.hpp"
#include "vsnav/control/final_approach.hpp"
#include "vsnav/control/heading_controller.hpp"
#include "vsnav/control/obstacle_envelope.hpp"
#include "vsnav/control/path_following.hpp"
#include "vsnav/control/potential_field.hpp"
#include "vsnav/control/servo_law.hpp"
#include "vsnav/control/spherical_switching.hpp"
#include "vsnav/control/unicycle.hpp"
#include "vsnav/laser/collision_prediction.hpp"
#include "vsnav/laser/local_obstacle_memory.hpp"
#include "vsnav/laser/seen_space.hpp"
#include "vsnav/navigation/clearance_margin.hpp"
#include "vsnav/laser/obstacle_model.hpp"
#include "vsnav/laser/obstacle_tracker.hpp"
#include "vsnav/navigation/behavior_machine.hpp"
#include "vsnav/navigation/motion_estimate.hpp"
#include "vsnav/navigation/route_progress.hpp"
#include "vsnav/navigation/route_teacher.hpp"
#include "vsnav/navigation/spherical_goal_task.hpp"
#include "vsnav/navigation/target_memory.hpp"
#include "vsnav/vision/landmark_tracker.hpp"

namespace vsnav::navigation {

/// The robot's body as the navigator models it (the simulator's mission loop copies the scenario's robot in).
struct RobotParams {
  double radius = 0.25;  //!< [m] radius of the circular footprint used by collision prediction, > 0
  /// What the base accepts: the thesis robot's 0.4 m/s and 60°/s (sim's defaults), 1 m/s², 4 rad/s².
  control::VelocityLimits limits{0.4, 1.0471975511965976, 1.0, 4.0};
};

/// The goal task: a visual servo law of vsnav::control, chosen by name.
struct ServoParams {
  /// control::servo_law_names(); the goal-reaching law ends at the desired pose despite the nonholonomy.
  std::string law = "goal-reaching";
  control::ServoLawParams law_params;
  /// `servo.final_approach.*`: how the goal-reaching law ends, lateral offset included
  control::FinalApproachParams final_approach;
  /// `servo.features`: what the point laws see. spherical (bearings, defined behind the camera) needs a law of
  /// spherical_law_names(); perspective keeps image points and a point law has no command while a corner is
  /// behind the image plane.
  FeatureModel features = FeatureModel::perspective;
  control::SphericalSwitchingParams switching;  //!< `servo.switching.*`: the law sibvs-switching (THESIS §8)
  /// [m] sibvs-switching plans again from step 1 when step 4, near the goal, finds the robot further than this to
  /// the side of the goal axis (SphericalGoalTask), > 0; below the 2 cm the scheme must end within
  double switching_replan_offset = 0.015;
  double switching_replan_distance = 0.1;  //!< [m] "near the goal": this close along the axis, > 0
};

/// How an avoidance ends (THESIS §7).
enum class DeactivationRule {
  escape,         //!< "escape": the escape condition of eq. 2.15 and λ's ramp (control::AvoidanceBlender)
  straight_line,  //!< "straight-line": leave when |ω_co| > |ω_virtual| and both turn the same way
};

/// How the robot goes round an obstacle (THESIS §5).
enum class AvoidanceMethod {
  path_following,   //!< "path-following": Samson's law on the envelope ξ₀ (eq. 2.11 on eq. 2.10's errors)
  potential_field,  //!< "potential-field": the repulsion of eqs. 2.16–2.19, every obstacle within d₊ at once
};

DeactivationRule deactivation_rule_from_name(std::string_view name, const std::string& key_path);
std::string_view to_string(DeactivationRule rule);
AvoidanceMethod avoidance_method_from_name(std::string_view name, const std::string& key_path);
std::string_view to_string(AvoidanceMethod method);

struct AvoidanceParams {
  bool enabled = true;  //!< false: visual servoing alone (the no-avoidance method; nothing stops the robot)
  AvoidanceMethod method = AvoidanceMethod::path_following;
  /// d₀ and d₊: the one place the navigator's envelopes are set (the laser module's boundary errors and the
  /// control module's blending both get these). d₀ = 0.6 m: the footprint radius plus 0.35 m margin
  /// (docs/control.md chose it by its avoidance sweep); d₊ = 1.1 m.
  control::AvoidanceEnvelopes envelopes;
  control::SwitchingMode switching = control::SwitchingMode::smooth;
  double release_step = 0.02;      //!< [1] λ decrease per tick after escape (control::AvoidanceBlender), (0, 1]
  double linear_velocity = 0.2;    //!< υ [m/s] along the envelope (THESIS §9's avoidance simulation), > 0
  control::PathFollowingGains envelope_gains{4.0};  //!< k of eq. 2.11 on ξ₀ (docs/control.md's sweep)
  control::PotentialFieldGains potential_field;     //!< k₁, k₂, k_υ, k_ω, D_x
  DeactivationRule deactivation = DeactivationRule::escape;
  control::PathFollowingGains line_gains{1.0};      //!< k of the virtual line-following law (straight-line rule)
  /// [s] an avoidance that moves the robot less than 0.15 m in this long is blocked (a wall or another
  /// obstacle across the envelope, where the emergency check holds the robot) and goes round the other way, > 0
  double blocked_timeout = 4.0;
  /// [m] on a narrow passage's middle line, within this of the margin (robot radius + safety.min_clearance from the
  /// nearest point), the law's turn into that point becomes a turn along it (navigation::margin_slide_angular),
  /// ≥ 0; 0: never
  double margin_slide_band = 0.03;
};

struct SafetyParams {
  double laser_timeout = 0.35;  //!< [s] no scan newer than this → safe stop (3.5 periods of a 10 Hz laser), > 0
  /// [1] this many scans in a row with the same ranges bit for bit while the robot moves are a frozen driver
  /// (new stamps on an old scan) → safe stop until a scan differs; 4 is 0.3 s at 10 Hz, within the laser
  /// timeout, ≥ 2 (laser::FrozenScanDetector)
  int frozen_scans = 4;
  laser::CollisionPredictionParams prediction;  //!< horizon, control period, contact tolerance
  /// [m] motion prediction grows the footprint by this much: a path that would pass closer than this to an
  /// obstacle is a predicted collision and starts its avoidance, ≥ 0
  double prediction_margin = 0.1;
  /// [s] a contact predicted sooner than this under the command about to be sent takes away its forward
  /// speed (turning in place cannot hit anything with a disk footprint), > 0
  double emergency_time = 0.8;
  /// Obstacle points of recent scans, for the emergency check where the latest scan cannot see (behind the robot)
  laser::LocalObstacleMemoryParams memory;
  /// Where the laser has looked recently: a command that would move the robot's leading edge elsewhere within
  /// emergency_time loses its linear speed (backing up into the blind sector)
  laser::SeenSpaceParams seen_space;
  /// `safety.min_clearance`, `safety.slowdown_time`: the gap kept to every obstacle point, slowing down before it
  ClearanceMarginParams margin;
};

/// Moving obstacles (issue #23): the laser's obstacle tracker, whose moving tracks the collision prediction and the
/// emergency check move along their velocities.
struct TrackingConfig {
  bool enabled = false;            //!< false: every scan is taken as static (the static-obstacles method)
  laser::TrackingParams tracker;   //!< the tracker's own parameters
  /// [s] a moving obstacle the command, held, would meet (with the margin) sooner than this slows the robot in
  /// proportion, to a stop at the emergency time: it yields, > 0
  double yield_time = 2.5;
  /// [s] a moving obstacle that would come within the margin of the robot stopped sooner than this makes it step
  /// out of the way (WalkerEvasion), ≥ 0 (0: it only stops)
  double evade_time = 2.5;
  /// [s] the robot near its goal waits this long for someone standing on it before the mission fails, > 0
  double goal_wait = 20.0;
};

/// How the robot searches when it has never seen its target.
struct SearchParams {
  double turn_rate = 0.3;  //!< [rad/s] in place, counter-clockwise, > 0
};

struct NavigatorConfig {
  MotionSource motion = MotionSource::wheel_odometry;  //!< `motion`: odometry or stereo
  RobotParams robot;                                   //!< `robot.*`
  ServoParams servo;                                   //!< `servo.*`
  control::HeadingControllerParams heading;            //!< `heading.*`: re-acquisition (eqs. 3.27–3.29)
  AvoidanceParams avoidance;                           //!< `avoidance.*`
  laser::ObstacleModelParams laser;                    //!< `laser.*`: laser::set_parameter's keys
  SafetyParams safety;                                 //!< `safety.*`
  TrackingConfig tracking;                             //!< `tracking.*`: moving obstacles
  vision::LandmarkTrackerParams tracker;               //!< `tracker.*`: detector and ESM
  TargetMemoryParams memory;                           //!< `memory.*`: visual data estimation
  BehaviorParams behavior;                             //!< `behavior.*`: timeouts
  RouteParams route;                                   //!< `route.*`: a route's repeat
  TeachParams teach;                                   //!< `teach.*`: a route's teaching (`vsnav teach`)
  SearchParams search;                                 //!< `search.*`
  StereoMotionParams stereo;                           //!< `stereo.*`: stereo visual odometry (motion: stereo)
};

/// Throws ConfigError naming the first parameter out of its range (`navigator.avoidance.d0: …`), with the
/// allowed range, and for combinations that cannot work (a footprint that does not fit inside ξ₀, an
/// unknown servo law).
void validate(const NavigatorConfig& config);

/// Sets one parameter from text: `key` is a dotted path (`avoidance.d0`, optionally prefixed `navigator.`),
/// `value` a number, true/false or a name. Throws ConfigError for an unknown key (naming the section's known
/// keys), a value that does not parse; ranges are checked by validate().
void set_parameter(NavigatorConfig& config, std::string_view key, std::string_view value);

/// Every key set_parameter accepts (without the `navigator.` prefix), sorted.
std::vector<std::string> navigator_parameter_keys();

/// `base` with the parameters of a YAML map (the scenario's `navigator:` section, or a whole file of that
/// map) applied, then validated. Nested maps give dotted keys (`avoidance: {d0: 0.7}` is `avoidance.d0`).
/// Empty text gives `base`, validated. Throws ConfigError naming the key path.
NavigatorConfig parse_navigator_config(std::string_view yaml_text, const NavigatorConfig& base = {});

/// The same from a file; InputError when it cannot be read, ConfigError naming the key path and the file.
NavigatorConfig load_navigator_config(const std::filesystem::path& file, const NavigatorConfig& base = {});

/// `config` with `--set` assignments `key.path=value` applied in order, then validated. Throws ConfigError
/// for an assignment without '=' and as set_parameter and validate do.
NavigatorConfig apply_overrides(const NavigatorConfig& config, std::span<const std::string> assignments);

}  // namespace vsnav::navigation
