#include "vsnav/navigation/navigator_config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "vsnav/error.hpp"
#include "vsnav/parameter_checks.hpp"

namespace vsnav::navigation {

namespace {

constexpr std::string_view kRoot = "navigator";

std::string full_key(std::string_view key) { return std::string(kRoot) + "." + std::string(key); }

/// One value given as text, with the key it was given for (for the messages).
class Text {
 public:
  Text(std::string_view key, std::string_view value) : key_(key), value_(value) {}

  double number() const {
    double result = 0.0;
    const char* begin = value_.data();
    const char* end = value_.data() + value_.size();
    if (!value_.empty() && *begin == '+') {
      ++begin;
    }
    const auto [stop, error] = std::from_chars(begin, end, result);
    if (value_.empty() || error != std::errc() || stop != end) {
      throw ConfigError(full_key(key_), "'" + std::string(value_) + "' is not a number");
    }
    return result;
  }
  int integer() const {
    const double value = number();
    if (value != std::floor(value) || std::abs(value) > 1e9) {
      throw ConfigError(full_key(key_), "must be a whole number (got " + std::string(value_) + ")");
    }
    return static_cast<int>(value);
  }
  bool boolean() const {
    if (value_ == "true") {
      return true;
    }
    if (value_ == "false") {
      return false;
    }
    throw ConfigError(full_key(key_), "must be true or false (got '" + std::string(value_) + "')");
  }
  /// A list of numbers: "a, b, …", optionally in brackets (a YAML sequence arrives joined by commas).
  std::vector<double> numbers() const {
    std::string_view list = value_;
    if (list.size() >= 2 && list.front() == '[' && list.back() == ']') {
      list = list.substr(1, list.size() - 2);
    }
    std::vector<double> result;
    while (!list.empty()) {
      const std::size_t comma = list.find(',');
      std::string_view item = list.substr(0, comma);
      while (!item.empty() && item.front() == ' ') {
        item.remove_prefix(1);
      }
      while (!item.empty() && item.back() == ' ') {
        item.remove_suffix(1);
      }
      result.push_back(Text(key_, item).number());
      if (comma == std::string_view::npos) {
        break;
      }
      list.remove_prefix(comma + 1);
    }
    if (result.empty()) {
      throw ConfigError(full_key(key_), "expected a list of numbers, e.g. [1.0, 0.8] (got '" + std::string(value_) + "')");
    }
    return result;
  }
  std::string text() const { return std::string(value_); }
  std::string key_path() const { return full_key(key_); }

 private:
  std::string_view key_;
  std::string_view value_;
};

using Setter = std::function<void(NavigatorConfig&, const Text&)>;

const std::map<std::string, Setter, std::less<>>& setters() {
  static const std::map<std::string, Setter, std::less<>> table = [] {
    std::map<std::string, Setter, std::less<>> t;
    // Each entry: the key, and how it sets its field from text; `field` returns a reference to the field.
    const auto number = [&t](const std::string& key, auto field) {
      t[key] = [field](NavigatorConfig& c, const Text& v) { field(c) = v.number(); };
    };
    const auto integer = [&t](const std::string& key, auto field) {
      t[key] = [field](NavigatorConfig& c, const Text& v) { field(c) = v.integer(); };
    };
    const auto boolean = [&t](const std::string& key, auto field) {
      t[key] = [field](NavigatorConfig& c, const Text& v) { field(c) = v.boolean(); };
    };
    t["motion"] = [](NavigatorConfig& c, const Text& v) { c.motion = motion_source_from_name(v.text(), v.key_path()); };
    number("robot.radius", [](NavigatorConfig& c) -> auto& { return c.robot.radius; });
    number("robot.limits.max_linear_speed", [](NavigatorConfig& c) -> auto& { return c.robot.limits.max_linear_speed; });
    number("robot.limits.max_angular_speed", [](NavigatorConfig& c) -> auto& { return c.robot.limits.max_angular_speed; });
    number("robot.limits.max_linear_acceleration", [](NavigatorConfig& c) -> auto& { return c.robot.limits.max_linear_acceleration; });
    number("robot.limits.max_angular_acceleration", [](NavigatorConfig& c) -> auto& { return c.robot.limits.max_angular_acceleration; });

    t["servo.law"] = [](NavigatorConfig& c, const Text& v) { c.servo.law = v.text(); };
    number("servo.gain", [](NavigatorConfig& c) -> auto& { return c.servo.law_params.gain; });
    t["servo.linear_velocity_mode"] = [](NavigatorConfig& c, const Text& v) {
      if (v.text() == "constant") {
        c.servo.law_params.linear_velocity_mode = control::LinearVelocityMode::constant;
      } else if (v.text() == "profile") {
        c.servo.law_params.linear_velocity_mode = control::LinearVelocityMode::profile;
      } else {
        throw ConfigError(v.key_path(), "must be constant or profile (got '" + v.text() + "')");
      }
    };
    number("servo.linear_velocity", [](NavigatorConfig& c) -> auto& { return c.servo.law_params.linear_velocity; });
    number("servo.profile_error_scale", [](NavigatorConfig& c) -> auto& { return c.servo.law_params.profile_error_scale; });
    number("servo.uniform_depth", [](NavigatorConfig& c) -> auto& { return c.servo.law_params.uniform_depth; });
    number("servo.max_linear_velocity", [](NavigatorConfig& c) -> auto& { return c.servo.law_params.max_linear_velocity; });
    number("servo.max_angular_velocity", [](NavigatorConfig& c) -> auto& { return c.servo.law_params.max_angular_velocity; });
    number("servo.goal.distance_gain", [](NavigatorConfig& c) -> auto& { return c.servo.law_params.goal.distance_gain; });
    number("servo.goal.bearing_gain", [](NavigatorConfig& c) -> auto& { return c.servo.law_params.goal.bearing_gain; });
    number("servo.goal.heading_weight", [](NavigatorConfig& c) -> auto& { return c.servo.law_params.goal.heading_weight; });
    number("servo.goal.stop_distance", [](NavigatorConfig& c) -> auto& { return c.servo.law_params.goal.stop_distance; });
    number("servo.goal.stop_heading", [](NavigatorConfig& c) -> auto& { return c.servo.law_params.goal.stop_heading; });
    // Spherical features (THESIS §8): the feature model, the gains of the laws (b), (c) and the switching scheme.
    t["servo.features"] = [](NavigatorConfig& c, const Text& v) {
      c.servo.features = feature_model_from_name(v.text(), v.key_path());
    };
    number("servo.spherical.lambda_theta", [](NavigatorConfig& c) -> auto& { return c.servo.law_params.spherical.lambda_theta; });
    number("servo.spherical.lambda_phi", [](NavigatorConfig& c) -> auto& { return c.servo.law_params.spherical.lambda_phi; });
    number("servo.spherical.lambda_linear", [](NavigatorConfig& c) -> auto& { return c.servo.law_params.spherical.lambda_linear; });
    number("servo.spherical.lambda_angular", [](NavigatorConfig& c) -> auto& { return c.servo.law_params.spherical.lambda_angular; });
    number("servo.switching.rotation_gain", [](NavigatorConfig& c) -> auto& { return c.servo.switching.rotation_gain; });
    number("servo.switching.translation_gain", [](NavigatorConfig& c) -> auto& { return c.servo.switching.translation_gain; });
    number("servo.switching.skip_cone", [](NavigatorConfig& c) -> auto& { return c.servo.switching.skip_cone; });
    number("servo.switching.heading_tolerance", [](NavigatorConfig& c) -> auto& { return c.servo.switching.heading_tolerance; });
    number("servo.switching.axis_tolerance", [](NavigatorConfig& c) -> auto& { return c.servo.switching.axis_tolerance; });
    number("servo.switching.goal_tolerance", [](NavigatorConfig& c) -> auto& { return c.servo.switching.goal_tolerance; });
    number("servo.switching.max_linear_velocity", [](NavigatorConfig& c) -> auto& { return c.servo.switching.max_linear_velocity; });
    number("servo.switching_replan_offset", [](NavigatorConfig& c) -> auto& { return c.servo.switching_replan_offset; });
    number("servo.switching_replan_distance", [](NavigatorConfig& c) -> auto& { return c.servo.switching_replan_distance; });
    number("servo.switching.max_angular_velocity", [](NavigatorConfig& c) -> auto& { return c.servo.switching.max_angular_velocity; });

    number("heading.gain", [](NavigatorConfig& c) -> auto& { return c.heading.gain; });
    number("heading.termination_threshold", [](NavigatorConfig& c) -> auto& { return c.heading.termination_threshold; });

    boolean("avoidance.enabled", [](NavigatorConfig& c) -> auto& { return c.avoidance.enabled; });
    t["avoidance.method"] = [](NavigatorConfig& c, const Text& v) {
      c.avoidance.method = avoidance_method_from_name(v.text(), v.key_path());
    };
    number("avoidance.d0", [](NavigatorConfig& c) -> auto& { return c.avoidance.envelopes.d0; });
    number("avoidance.d_plus", [](NavigatorConfig& c) -> auto& { return c.avoidance.envelopes.d_plus; });
    t["avoidance.switching"] = [](NavigatorConfig& c, const Text& v) {
      c.avoidance.switching = control::switching_mode_from_name(v.text(), v.key_path());
    };
    number("avoidance.release_step", [](NavigatorConfig& c) -> auto& { return c.avoidance.release_step; });
    number("avoidance.linear_velocity", [](NavigatorConfig& c) -> auto& { return c.avoidance.linear_velocity; });
    number("avoidance.blocked_timeout", [](NavigatorConfig& c) -> auto& { return c.avoidance.blocked_timeout; });
    number("avoidance.envelope_gain", [](NavigatorConfig& c) -> auto& { return c.avoidance.envelope_gains.k; });
    t["avoidance.deactivation"] = [](NavigatorConfig& c, const Text& v) {
      c.avoidance.deactivation = deactivation_rule_from_name(v.text(), v.key_path());
    };
    number("avoidance.line_gain", [](NavigatorConfig& c) -> auto& { return c.avoidance.line_gains.k; });
    number("avoidance.potential_field.k1", [](NavigatorConfig& c) -> auto& { return c.avoidance.potential_field.k1; });
    number("avoidance.potential_field.k2", [](NavigatorConfig& c) -> auto& { return c.avoidance.potential_field.k2; });
    number("avoidance.potential_field.k_linear", [](NavigatorConfig& c) -> auto& { return c.avoidance.potential_field.k_linear; });
    number("avoidance.potential_field.k_angular", [](NavigatorConfig& c) -> auto& { return c.avoidance.potential_field.k_angular; });
    number("avoidance.potential_field.control_point_offset", [](NavigatorConfig& c) -> auto& { return c.avoidance.potential_field.control_point_offset; });

    number("safety.laser_timeout", [](NavigatorConfig& c) -> auto& { return c.safety.laser_timeout; });
    integer("safety.frozen_scans", [](NavigatorConfig& c) -> auto& { return c.safety.frozen_scans; });
    number("safety.prediction_margin", [](NavigatorConfig& c) -> auto& { return c.safety.prediction_margin; });
    number("safety.emergency_time", [](NavigatorConfig& c) -> auto& { return c.safety.emergency_time; });
    number("safety.prediction.horizon", [](NavigatorConfig& c) -> auto& { return c.safety.prediction.horizon; });
    number("safety.prediction.control_period", [](NavigatorConfig& c) -> auto& { return c.safety.prediction.control_period; });
    number("safety.prediction.contact_tolerance", [](NavigatorConfig& c) -> auto& { return c.safety.prediction.contact_tolerance; });

    t["tracker.detector.features"] = [](NavigatorConfig& c, const Text& v) { c.tracker.detector.features = v.text(); };
    integer("tracker.detector.max_features", [](NavigatorConfig& c) -> auto& { return c.tracker.detector.feature_params.max_features; });
    integer("tracker.detector.reference_features_per_scale", [](NavigatorConfig& c) -> auto& { return c.tracker.detector.reference_features_per_scale; });
    integer("tracker.detector.min_inliers", [](NavigatorConfig& c) -> auto& { return c.tracker.detector.min_inliers; });
    t["tracker.detector.ransac.model"] = [](NavigatorConfig& c, const Text& v) {
      try {
        c.tracker.detector.ransac.model = vision::homography_model_from_string(v.text());
      } catch (const InputError&) {
        throw ConfigError(v.key_path(), "must be full, planar or planar-refit (got '" + v.text() + "')");
      }
    };
    number("tracker.detector.ransac.inlier_threshold_px", [](NavigatorConfig& c) -> auto& { return c.tracker.detector.ransac.inlier_threshold_px; });
    integer("tracker.detector.ransac.max_iterations", [](NavigatorConfig& c) -> auto& { return c.tracker.detector.ransac.max_iterations; });
    number("tracker.detector.esm_min_level_size_px", [](NavigatorConfig& c) -> auto& { return c.tracker.detector.esm_min_level_size_px; });
    boolean("tracker.detector.far_search.enabled", [](NavigatorConfig& c) -> auto& { return c.tracker.detector.far_search.enabled; });
    number("tracker.detector.far_search.min_width_px", [](NavigatorConfig& c) -> auto& { return c.tracker.detector.far_search.min_width_px; });
    number("tracker.detector.far_search.max_width_px", [](NavigatorConfig& c) -> auto& { return c.tracker.detector.far_search.max_width_px; });
    number("tracker.detector.far_search.width_step", [](NavigatorConfig& c) -> auto& { return c.tracker.detector.far_search.width_step; });
    t["tracker.detector.far_search.compressions"] = [](NavigatorConfig& c, const Text& v) {
      c.tracker.detector.far_search.compressions = v.numbers();
    };
    number("tracker.detector.far_search.min_template_px", [](NavigatorConfig& c) -> auto& { return c.tracker.detector.far_search.min_template_px; });
    number("tracker.detector.far_search.min_score", [](NavigatorConfig& c) -> auto& { return c.tracker.detector.far_search.min_score; });
    integer("tracker.detector.far_search.max_candidates", [](NavigatorConfig& c) -> auto& { return c.tracker.detector.far_search.max_candidates; });
    number("tracker.detector.far_search.min_zncc", [](NavigatorConfig& c) -> auto& { return c.tracker.detector.far_search.min_zncc; });
    boolean("tracker.esm.match_scale", [](NavigatorConfig& c) -> auto& { return c.tracker.esm.match_scale; });
    boolean("tracker.predict_motion", [](NavigatorConfig& c) -> auto& { return c.tracker.predict_motion; });
    integer("tracker.esm.pyramid_levels", [](NavigatorConfig& c) -> auto& { return c.tracker.esm.pyramid_levels; });
    integer("tracker.esm.sampling_step", [](NavigatorConfig& c) -> auto& { return c.tracker.esm.sampling_step; });
    integer("tracker.esm.max_iterations", [](NavigatorConfig& c) -> auto& { return c.tracker.esm.max_iterations; });
    number("tracker.esm.convergence_px", [](NavigatorConfig& c) -> auto& { return c.tracker.esm.convergence_px; });
    number("tracker.esm.min_zncc", [](NavigatorConfig& c) -> auto& { return c.tracker.esm.min_zncc; });
    number("tracker.esm.min_visible_fraction", [](NavigatorConfig& c) -> auto& { return c.tracker.esm.min_visible_fraction; });

    boolean("memory.loss_handling", [](NavigatorConfig& c) -> auto& { return c.memory.loss_handling; });
    t["memory.model"] = [](NavigatorConfig& c, const Text& v) {
      c.memory.model = target_model_from_name(v.text(), v.key_path());
    };
    number("memory.initial_plane_distance", [](NavigatorConfig& c) -> auto& { return c.memory.initial_plane_distance; });
    number("memory.min_baseline", [](NavigatorConfig& c) -> auto& { return c.memory.min_baseline; });
    number("memory.max_baseline", [](NavigatorConfig& c) -> auto& { return c.memory.max_baseline; });
    integer("memory.plane_distance_pairs", [](NavigatorConfig& c) -> auto& { return c.memory.plane_distance_pairs; });
    number("memory.goal_filter_gain", [](NavigatorConfig& c) -> auto& { return c.memory.goal_filter_gain; });

    // Stereo visual odometry (motion: stereo): the vision module's StereoOdometryParams, then the checks.
    t["stereo.features"] = [](NavigatorConfig& c, const Text& v) { c.stereo.odometry.features = v.text(); };
    integer("stereo.max_features", [](NavigatorConfig& c) -> auto& { return c.stereo.odometry.max_features; });
    number("stereo.matching.ratio", [](NavigatorConfig& c) -> auto& { return c.stereo.odometry.matching.ratio; });
    number("stereo.matching.min_disparity_px", [](NavigatorConfig& c) -> auto& { return c.stereo.odometry.matching.min_disparity_px; });
    number("stereo.matching.max_disparity_px", [](NavigatorConfig& c) -> auto& { return c.stereo.odometry.matching.max_disparity_px; });
    number("stereo.matching.row_tolerance_px", [](NavigatorConfig& c) -> auto& { return c.stereo.odometry.matching.row_tolerance_px; });
    number("stereo.matching.max_flow_px", [](NavigatorConfig& c) -> auto& { return c.stereo.odometry.matching.max_flow_px; });
    boolean("stereo.subpixel_refinement", [](NavigatorConfig& c) -> auto& { return c.stereo.odometry.subpixel_refinement; });
    integer("stereo.subpixel.half_window", [](NavigatorConfig& c) -> auto& { return c.stereo.odometry.subpixel.half_window; });
    integer("stereo.subpixel.search_px", [](NavigatorConfig& c) -> auto& { return c.stereo.odometry.subpixel.search_px; });
    number("stereo.ransac.inlier_threshold_px", [](NavigatorConfig& c) -> auto& { return c.stereo.odometry.ransac.inlier_threshold_px; });
    number("stereo.ransac.confidence", [](NavigatorConfig& c) -> auto& { return c.stereo.odometry.ransac.confidence; });
    integer("stereo.ransac.max_iterations", [](NavigatorConfig& c) -> auto& { return c.stereo.odometry.ransac.max_iterations; });
    integer("stereo.ransac.gauss_newton_iterations", [](NavigatorConfig& c) -> auto& { return c.stereo.odometry.ransac.gauss_newton_iterations; });
    integer("stereo.ransac.min_inliers", [](NavigatorConfig& c) -> auto& { return c.stereo.odometry.ransac.min_inliers; });
    number("stereo.keyframe_translation", [](NavigatorConfig& c) -> auto& { return c.stereo.odometry.keyframe_translation; });
    number("stereo.keyframe_rotation", [](NavigatorConfig& c) -> auto& { return c.stereo.odometry.keyframe_rotation; });
    integer("stereo.keyframe_min_inliers", [](NavigatorConfig& c) -> auto& { return c.stereo.odometry.keyframe_min_inliers; });
    t["stereo.seed"] = [](NavigatorConfig& c, const Text& v) {
      const double seed = v.number();
      if (seed < 0.0 || seed != std::floor(seed) || seed > 9007199254740992.0) {
        throw ConfigError(v.key_path(), "must be a whole number >= 0 (got " + v.text() + ")");
      }
      c.stereo.odometry.seed = static_cast<std::uint64_t>(seed);
    };
    number("stereo.max_vertical_step", [](NavigatorConfig& c) -> auto& { return c.stereo.max_vertical_step; });
    number("stereo.max_tilt_step", [](NavigatorConfig& c) -> auto& { return c.stereo.max_tilt_step; });
    number("stereo.max_wheel_disagreement", [](NavigatorConfig& c) -> auto& { return c.stereo.max_wheel_disagreement; });
    number("stereo.max_wheel_disagreement_angle", [](NavigatorConfig& c) -> auto& { return c.stereo.max_wheel_disagreement_angle; });

    number("behavior.search_timeout", [](NavigatorConfig& c) -> auto& { return c.behavior.search_timeout; });
    number("behavior.lost_timeout", [](NavigatorConfig& c) -> auto& { return c.behavior.lost_timeout; });
    number("search.turn_rate", [](NavigatorConfig& c) -> auto& { return c.search.turn_rate; });
    return t;
  }();
  return table;
}

// The laser pipeline's own keys (laser::set_parameter), listed here for the key list and the messages.
const std::vector<std::string>& laser_keys() {
  static const std::vector<std::string> keys{
      "laser.filter.isolated_point_threshold", "laser.segmentation.break_distance", "laser.segmentation.min_points",
      "laser.merge.small_gap_max_angle",       "laser.merge.small_gap_distance",    "laser.merge.large_gap_distance",
      "laser.polygonal_chain.split_threshold", "laser.polygonal_chain.least_squares_refinement",
      "laser.convex_chain.split_threshold",    "laser.spline_method"};
  return keys;
}

// A ConfigError from another module's validation, its key moved under `navigator.<section>`.
[[noreturn]] void rethrow_under(const ConfigError& error, std::string_view from_prefix, const std::string& to_prefix) {
  std::string key = error.key_path();
  if (key.starts_with(from_prefix)) {
    key = to_prefix + key.substr(from_prefix.size());
  } else {
    key = to_prefix + key;
  }
  const std::string message = error.problem();
  throw ConfigError(key, message);
}

std::string known_keys_near(std::string_view key) {
  const std::string_view section = key.substr(0, key.find('.'));
  std::string known;
  for (const std::string& candidate : navigator_parameter_keys()) {
    if (candidate.starts_with(section) && (candidate.size() == section.size() || candidate[section.size()] == '.')) {
      known += (known.empty() ? "" : ", ") + candidate;
    }
  }
  if (known.empty()) {
    for (const std::string& candidate : navigator_parameter_keys()) {
      const std::string top = candidate.substr(0, candidate.find('.'));
      if (known.find(top) == std::string::npos) {
        known += (known.empty() ? "" : ", ") + top;
      }
    }
    return "known sections: " + known;
  }
  return "known keys: " + known;
}

// The keys whose value is a list of numbers.
const std::set<std::string, std::less<>>& list_keys() {
  static const std::set<std::string, std::less<>> keys{"tracker.detector.far_search.compressions"};
  return keys;
}

// Nested maps → dotted keys; scalars and the lists of list_keys() set, anything else refused.
void apply_node(NavigatorConfig& config, const YAML::Node& node, const std::string& key) {
  if (node.IsMap()) {
    for (const auto& entry : node) {
      std::string name;
      try {
        name = entry.first.as<std::string>();
      } catch (const YAML::Exception&) {
        throw ConfigError(key.empty() ? std::string(kRoot) : full_key(key), "keys must be names");
      }
      apply_node(config, entry.second, key.empty() ? name : key + "." + name);
    }
    return;
  }
  if (key.empty()) {
    if (node.IsNull()) {
      return;
    }
    throw ConfigError(std::string(kRoot), "expected a map of parameters (e.g. avoidance: {d0: 0.6})");
  }
  if (node.IsSequence() && list_keys().contains(key)) {
    std::string joined;
    for (const auto& item : node) {
      if (!item.IsScalar()) {
        throw ConfigError(full_key(key), "expected a list of numbers, e.g. [1.0, 0.8]");
      }
      joined += (joined.empty() ? "" : ", ") + item.Scalar();
    }
    set_parameter(config, key, joined);
    return;
  }
  if (!node.IsScalar()) {
    throw ConfigError(full_key(key), "expected a single value, not a list or a map");
  }
  set_parameter(config, key, node.Scalar());
}

}  // namespace

DeactivationRule deactivation_rule_from_name(std::string_view name, const std::string& key_path) {
  if (name == "escape") {
    return DeactivationRule::escape;
  }
  if (name == "straight-line") {
    return DeactivationRule::straight_line;
  }
  throw ConfigError(key_path, "must be escape or straight-line (got '" + std::string(name) + "')");
}

std::string_view to_string(DeactivationRule rule) {
  return rule == DeactivationRule::escape ? "escape" : "straight-line";
}

AvoidanceMethod avoidance_method_from_name(std::string_view name, const std::string& key_path) {
  if (name == "path-following") {
    return AvoidanceMethod::path_following;
  }
  if (name == "potential-field") {
    return AvoidanceMethod::potential_field;
  }
  throw ConfigError(key_path, "must be path-following or potential-field (got '" + std::string(name) + "')");
}

std::string_view to_string(AvoidanceMethod method) {
  return method == AvoidanceMethod::path_following ? "path-following" : "potential-field";
}

void validate(const NavigatorConfig& config) {
  const std::string root(kRoot);
  require_positive(config.robot.radius, root + ".robot", "radius", "m");
  control::validate(config.robot.limits, root + ".robot.limits");

  const std::vector<std::string>& laws = control::servo_law_names();
  if (std::find(laws.begin(), laws.end(), config.servo.law) == laws.end() && config.servo.law != kSwitchingLawName) {
    std::string known;
    for (const std::string& law : laws) {
      known += (known.empty() ? "" : ", ") + law;
    }
    known += ", " + std::string(kSwitchingLawName);
    throw ConfigError(root + ".servo.law", "unknown servo law '" + config.servo.law + "' (known: " + known + ")");
  }
  control::validate(config.servo.law_params, root + ".servo");
  validate_spherical_servo(config.servo.law, config.servo.features, config.servo.switching, root + ".servo");
  require_positive(config.servo.switching_replan_offset, root + ".servo", "switching_replan_offset", "m");
  require_positive(config.servo.switching_replan_distance, root + ".servo", "switching_replan_distance", "m");
  control::validate(config.heading, root + ".heading");

  const AvoidanceParams& avoidance = config.avoidance;
  control::validate(avoidance.envelopes, root + ".avoidance");
  if (config.robot.radius >= avoidance.envelopes.d0) {
    throw ConfigError(root + ".avoidance.d0", "must exceed the robot's radius " + format_number(config.robot.radius) +
                                                  " m (got " + format_number(avoidance.envelopes.d0) +
                                                  "), or following the envelope ξ₀ would touch the obstacle");
  }
  require_in(avoidance.release_step, 0.0, 1.0, root + ".avoidance", "release_step", true);
  require_positive(avoidance.linear_velocity, root + ".avoidance", "linear_velocity", "m/s");
  require_positive(avoidance.blocked_timeout, root + ".avoidance", "blocked_timeout", "s");
  require_positive(avoidance.envelope_gains.k, root + ".avoidance", "envelope_gain", "1/m");
  control::validate(avoidance.potential_field, root + ".avoidance.potential_field");
  require_positive(avoidance.line_gains.k, root + ".avoidance", "line_gain", "1/m");

  try {
    laser::validate(config.laser);
  } catch (const ConfigError& error) {
    rethrow_under(error, "laser.", root + ".laser.");
  }
  require_positive(config.safety.laser_timeout, root + ".safety", "laser_timeout", "s");
  require_in(config.safety.frozen_scans, 2.0, 1000.0, root + ".safety", "frozen_scans");
  require_positive(config.safety.emergency_time, root + ".safety", "emergency_time", "s");
  require_in(config.safety.prediction_margin, 0.0, 1.0, root + ".safety", "prediction_margin");
  try {
    laser::validate(config.safety.prediction);
  } catch (const ConfigError& error) {
    rethrow_under(error, "laser.collision.", root + ".safety.prediction.");
  }
  try {
    config.tracker.validate();
  } catch (const ConfigError& error) {
    const std::string& key = error.key_path();
    const bool nested = key.starts_with("detector.") || key.starts_with("esm.");
    rethrow_under(error, "", root + (nested ? ".tracker." : ".tracker.detector."));
  }
  validate(config.memory, root + ".memory");
  validate(config.behavior, root + ".behavior");
  require_positive(config.search.turn_rate, root + ".search", "turn_rate", "rad/s");
  validate(config.stereo, root + ".stereo");
}

void set_parameter(NavigatorConfig& config, std::string_view key, std::string_view value) {
  if (key.starts_with("navigator.")) {
    key.remove_prefix(kRoot.size() + 1);
  }
  if (key.starts_with("laser.")) {
    try {
      laser::set_parameter(config.laser, key, value);
    } catch (const ConfigError& error) {
      const bool unknown = error.problem().starts_with("unknown");
      if (unknown) {
        throw ConfigError(full_key(key), "unknown parameter (" + known_keys_near(key) + ")");
      }
      rethrow_under(error, "laser.", full_key("laser."));
    }
    return;
  }
  const auto setter = setters().find(key);
  if (setter == setters().end()) {
    throw ConfigError(full_key(key), "unknown parameter (" + known_keys_near(key) + ")");
  }
  setter->second(config, Text(key, value));
}

std::vector<std::string> navigator_parameter_keys() {
  std::vector<std::string> keys;
  for (const auto& entry : setters()) {
    keys.push_back(entry.first);
  }
  keys.insert(keys.end(), laser_keys().begin(), laser_keys().end());
  std::sort(keys.begin(), keys.end());
  return keys;
}

NavigatorConfig parse_navigator_config(std::string_view yaml_text, const NavigatorConfig& base) {
  NavigatorConfig config = base;
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::Exception& e) {
    throw ConfigError(std::string(kRoot), "not valid YAML: " + e.msg + " at line " + std::to_string(e.mark.line + 1));
  }
  apply_node(config, root, "");
  validate(config);
  return config;
}

NavigatorConfig load_navigator_config(const std::filesystem::path& file, const NavigatorConfig& base) {
  std::ifstream in(file);
  if (!in) {
    throw InputError("cannot open the navigator configuration file '" + file.string() + "'");
  }
  std::stringstream text;
  text << in.rdbuf();
  try {
    return parse_navigator_config(text.str(), base);
  } catch (const ConfigError& e) {
    throw ConfigError(e.key_path(), e.problem() + " (in " + file.string() + ")");
  }
}

NavigatorConfig apply_overrides(const NavigatorConfig& config, std::span<const std::string> assignments) {
  NavigatorConfig updated = config;
  for (const std::string& assignment : assignments) {
    const std::size_t equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw ConfigError("--set", "expected key.path=value (e.g. avoidance.d0=0.7), got '" + assignment + "'");
    }
    set_parameter(updated, std::string_view(assignment).substr(0, equals), std::string_view(assignment).substr(equals + 1));
  }
  validate(updated);
  return updated;
}

}  // namespace vsnav::navigation
