#include "vsnav/navigation/navigator_config.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <type_traits>
#include <vector>

#include "vsnav/control/obstacle_envelope.hpp"
#include "vsnav/error.hpp"
#include "vsnav/laser/obstacle_boundary.hpp"
#include "vsnav/navigation/navigation_method.hpp"

namespace {

using ::testing::HasSubstr;
using vsnav::ConfigError;
using vsnav::navigation::NavigatorConfig;
using vsnav::navigation::parse_navigator_config;

// Runs `action` expecting a ConfigError at `key_path` whose message contains `words`.
template <typename Action>
void expect_config_error(Action&& action, const std::string& key_path, const std::string& words) {
  try {
    action();
    ADD_FAILURE() << "no ConfigError; expected one at " << key_path;
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.key_path(), key_path) << error.what();
    EXPECT_THAT(error.what(), HasSubstr(words));
  }
}

TEST(NavigatorConfig, DefaultsAreValidAndShareOneEnvelopeDistance) {
  const NavigatorConfig config;
  EXPECT_NO_THROW(vsnav::navigation::validate(config));
  EXPECT_DOUBLE_EQ(config.avoidance.envelopes.d0, 0.6);
  EXPECT_DOUBLE_EQ(config.avoidance.envelopes.d_plus, 1.1);
  EXPECT_EQ(config.servo.law, "goal-reaching");
}

// One enum and one set of envelope defaults for the laser module (errors on ξ₀, ξ₊, the `vsnav laser` plot)
// and the control module (blending, potential field): both come from geometry/circumnavigation.hpp.
static_assert(std::is_same_v<vsnav::laser::Circumnavigation, vsnav::control::Circumnavigation>);

TEST(NavigatorConfig, TheLaserAndControlModulesDefaultToTheNavigatorsEnvelopes) {
  const NavigatorConfig config;
  EXPECT_EQ(vsnav::laser::EnvelopeDistances{}.inner, config.avoidance.envelopes.d0);
  EXPECT_EQ(vsnav::laser::EnvelopeDistances{}.outer, config.avoidance.envelopes.d_plus);
  EXPECT_EQ(vsnav::control::AvoidanceEnvelopes{}.d0, config.avoidance.envelopes.d0);
  EXPECT_EQ(vsnav::control::AvoidanceEnvelopes{}.d_plus, config.avoidance.envelopes.d_plus);
}

TEST(NavigatorConfig, NestedYamlMapsSetDottedKeys) {
  const NavigatorConfig config = parse_navigator_config(R"(
avoidance: {d0: 0.7, d_plus: 1.3, switching: direct, method: potential-field}
servo: {law: pbvs, goal: {position_tolerance: 0.02}}
laser: {segmentation: {break_distance: 0.25}}
memory: {model: known-target, loss_handling: false}
tracker: {esm: {min_zncc: 0.6}, detector: {ransac: {model: planar-refit}}}
)");
  EXPECT_DOUBLE_EQ(config.avoidance.envelopes.d0, 0.7);
  EXPECT_DOUBLE_EQ(config.avoidance.envelopes.d_plus, 1.3);
  EXPECT_EQ(config.avoidance.switching, vsnav::control::SwitchingMode::direct);
  EXPECT_EQ(config.avoidance.method, vsnav::navigation::AvoidanceMethod::potential_field);
  EXPECT_EQ(config.servo.law, "pbvs");
  EXPECT_DOUBLE_EQ(config.servo.law_params.goal.position_tolerance, 0.02);
  EXPECT_DOUBLE_EQ(config.laser.segmentation.break_distance, 0.25);
  EXPECT_EQ(config.memory.model, vsnav::navigation::TargetModel::known_target);
  EXPECT_FALSE(config.memory.loss_handling);
  EXPECT_DOUBLE_EQ(config.tracker.esm.min_zncc, 0.6);
  EXPECT_EQ(config.tracker.detector.ransac.model, vsnav::vision::HomographyModel::planar_refit);
}

TEST(NavigatorConfig, EmptyTextGivesTheBase) {
  NavigatorConfig base;
  base.avoidance.linear_velocity = 0.15;
  EXPECT_DOUBLE_EQ(parse_navigator_config("", base).avoidance.linear_velocity, 0.15);
}

TEST(NavigatorConfig, UnknownKeysNameTheirPathAndTheKnownOnes) {
  expect_config_error([] { parse_navigator_config("avoidance: {dzero: 1}"); }, "navigator.avoidance.dzero",
                      "avoidance.d0");
  expect_config_error([] { parse_navigator_config("wheels: 2"); }, "navigator.wheels", "known sections");
  expect_config_error([] { parse_navigator_config("laser: {segmentation: {gap: 1}}"); },
                      "navigator.laser.segmentation.gap", "laser.segmentation.break_distance");
}

TEST(NavigatorConfig, SpaceLookedAtIsNotRememberedLongerThanItsObstacles) {
  expect_config_error([] { parse_navigator_config("safety: {seen_space: {max_age: 40}, memory: {max_age: 30}}"); },
                      "navigator.safety.seen_space.max_age", "safety.memory.max_age");
  EXPECT_NO_THROW(parse_navigator_config("safety: {seen_space: {max_age: 30}, memory: {max_age: 30}}"));
}

// Found by the navigator_config fuzzer: a NUL in a key ended the C string what() returns, so the message was
// cut short and re-keying it under `navigator.` read past its end.
TEST(NavigatorConfig, KeysWithControlBytesAreUnknownAndShownEscapedInFull) {
  const std::string key_with_nul = std::string("navigator.laser.s\0gap", 21);
  expect_config_error([] { parse_navigator_config("\"laser.s\\0gap\": 1"); }, key_with_nul, "unknown parameter");
  try {
    parse_navigator_config("\"laser.s\\0gap\": 1");
  } catch (const ConfigError& error) {
    EXPECT_THAT(error.what(), ::testing::StartsWith("navigator.laser.s\\x00gap: unknown parameter (known keys: "));
    EXPECT_THAT(error.problem(), ::testing::StartsWith("unknown parameter"));
  }
  expect_config_error([] { parse_navigator_config("\"avoidance\\x01\": {d0: 1}"); }, "navigator.avoidance\x01.d0",
                      "known sections");
}

TEST(NavigatorConfig, ValuesOutOfRangeNameTheirPathAndRange) {
  expect_config_error([] { parse_navigator_config("avoidance: {d0: 1.5}"); }, "navigator.avoidance.d_plus", "");
  expect_config_error([] { parse_navigator_config("avoidance: {d0: 0.2}"); }, "navigator.avoidance.d0",
                      "robot's radius");
  expect_config_error([] { parse_navigator_config("safety: {laser_timeout: 0}"); }, "navigator.safety.laser_timeout",
                      "> 0");
  expect_config_error([] { parse_navigator_config("safety: {frozen_scans: 1}"); }, "navigator.safety.frozen_scans",
                      "[2, 1000]");
  expect_config_error([] { parse_navigator_config("avoidance: {release_step: 2}"); },
                      "navigator.avoidance.release_step", "(0, 1]");
  expect_config_error([] { parse_navigator_config("safety: {prediction: {horizon: -1}}"); },
                      "navigator.safety.prediction.horizon", "");
  expect_config_error([] { parse_navigator_config("tracker: {esm: {pyramid_levels: 9}}"); },
                      "navigator.tracker.esm.pyramid_levels", "must be in [1, 6] (got 9)");
  expect_config_error([] { parse_navigator_config("laser: {segmentation: {break_distance: -1}}"); },
                      "navigator.laser.segmentation.break_distance", "");
  expect_config_error([] { parse_navigator_config("servo: {law: magic}"); }, "navigator.servo.law", "goal-reaching");
}

TEST(NavigatorConfig, ValuesThatDoNotParseNameTheirPath) {
  expect_config_error([] { parse_navigator_config("avoidance: {d0: near}"); }, "navigator.avoidance.d0",
                      "not a number");
  expect_config_error([] { parse_navigator_config("avoidance: {enabled: perhaps}"); }, "navigator.avoidance.enabled",
                      "true or false");
  expect_config_error([] { parse_navigator_config("avoidance: {d0: [1, 2]}"); }, "navigator.avoidance.d0",
                      "single value");
  expect_config_error([] { parse_navigator_config("avoidance: {method: sideways}"); }, "navigator.avoidance.method",
                      "path-following or potential-field");
  expect_config_error([] { parse_navigator_config("motion: gps"); }, "navigator.motion", "odometry or stereo");
  expect_config_error([] { parse_navigator_config("[1, 2]"); }, "navigator", "map");
  expect_config_error([] { parse_navigator_config("avoidance: {d0: 0.7"); }, "navigator", "not valid YAML");
}

TEST(NavigatorConfig, ReadsTheFarSearchTheRefinementLevelsAndTheScaleMatchingAndNamesTheirPaths) {
  const NavigatorConfig config = parse_navigator_config(
      "tracker: {predict_motion: true, esm: {match_scale: false}, detector: {esm_min_level_size_px: 24, far_search: "
      "{enabled: false, min_width_px: 16, max_width_px: 50, width_step: 1.3, compressions: [1.0, 0.9, 0.7], "
      "min_template_px: 6, min_score: 0.7, max_candidates: 5, min_zncc: 0.9}}}");
  const auto& detector = config.tracker.detector;
  EXPECT_TRUE(config.tracker.predict_motion);
  EXPECT_FALSE(config.tracker.esm.match_scale);
  EXPECT_DOUBLE_EQ(detector.esm_min_level_size_px, 24.0);
  EXPECT_FALSE(detector.far_search.enabled);
  EXPECT_DOUBLE_EQ(detector.far_search.min_width_px, 16.0);
  EXPECT_DOUBLE_EQ(detector.far_search.max_width_px, 50.0);
  EXPECT_DOUBLE_EQ(detector.far_search.width_step, 1.3);
  EXPECT_EQ(detector.far_search.compressions, (std::vector<double>{1.0, 0.9, 0.7}));
  EXPECT_DOUBLE_EQ(detector.far_search.min_template_px, 6.0);
  EXPECT_DOUBLE_EQ(detector.far_search.min_score, 0.7);
  EXPECT_EQ(detector.far_search.max_candidates, 5);
  EXPECT_DOUBLE_EQ(detector.far_search.min_zncc, 0.9);

  NavigatorConfig overridden;
  vsnav::navigation::set_parameter(overridden, "tracker.detector.far_search.compressions", "[1, 0.75]");
  EXPECT_EQ(overridden.tracker.detector.far_search.compressions, (std::vector<double>{1.0, 0.75}));

  expect_config_error([] { parse_navigator_config("tracker: {detector: {esm_min_level_size_px: 0}}"); },
                      "navigator.tracker.detector.esm_min_level_size_px", "> 0");
  expect_config_error([] { parse_navigator_config("tracker: {detector: {far_search: {min_zncc: 1.5}}}"); },
                      "navigator.tracker.detector.far_search.min_zncc", "");
  expect_config_error([] { parse_navigator_config("tracker: {detector: {far_search: {compressions: [1, 0]}}}"); },
                      "navigator.tracker.detector.far_search.compressions", "");
  expect_config_error([] { parse_navigator_config("tracker: {detector: {far_search: {compressions: [1, wide]}}}"); },
                      "navigator.tracker.detector.far_search.compressions", "not a number");
  expect_config_error([] { parse_navigator_config("tracker: {detector: {far_search: {compressions: []}}}"); },
                      "navigator.tracker.detector.far_search.compressions", "list of numbers");
  expect_config_error([] { parse_navigator_config("tracker: {esm: {match_scale: maybe}}"); },
                      "navigator.tracker.esm.match_scale", "true or false");
}

TEST(NavigatorConfig, ReadsTheStereoOdometrysParametersAndNamesTheirPaths) {
  const NavigatorConfig config = parse_navigator_config(
      "motion: stereo\nstereo: {features: akaze, keyframe_translation: 0.2, ransac: {min_inliers: 20}, seed: 9, "
      "matching: {max_flow_px: 60}, subpixel: {half_window: 5}, max_wheel_disagreement: 0.08}");
  EXPECT_EQ(config.motion, vsnav::navigation::MotionSource::stereo);
  EXPECT_EQ(config.stereo.odometry.features, "akaze");
  EXPECT_DOUBLE_EQ(config.stereo.odometry.keyframe_translation, 0.2);
  EXPECT_EQ(config.stereo.odometry.ransac.min_inliers, 20);
  EXPECT_EQ(config.stereo.odometry.seed, 9u);
  EXPECT_DOUBLE_EQ(config.stereo.odometry.matching.max_flow_px, 60.0);
  EXPECT_EQ(config.stereo.odometry.subpixel.half_window, 5);
  EXPECT_DOUBLE_EQ(config.stereo.max_wheel_disagreement, 0.08);
  expect_config_error([] { parse_navigator_config("stereo: {features: harris}"); }, "navigator.stereo.features",
                      "unknown features");
  expect_config_error([] { parse_navigator_config("stereo: {ransac: {confidence: 1.5}}"); },
                      "navigator.stereo.ransac.confidence", "(0, 1)");
  expect_config_error([] { parse_navigator_config("stereo: {matching: {max_flow_px: -1}}"); },
                      "navigator.stereo.matching.max_flow_px", "> 0");
  expect_config_error([] { parse_navigator_config("stereo: {max_vertical_step: 0}"); },
                      "navigator.stereo.max_vertical_step", "> 0");
  expect_config_error([] { parse_navigator_config("stereo: {seed: -3}"); }, "navigator.stereo.seed", "must be a whole number");
  expect_config_error([] { parse_navigator_config("stereo: {baseline: 0.1}"); }, "navigator.stereo.baseline",
                      "unknown parameter");
}

TEST(NavigatorConfig, OverridesApplyInOrderAndAreValidated) {
  const std::vector<std::string> sets{"avoidance.d0=0.65", "navigator.servo.law=pbvs", "avoidance.d0=0.7",
                                      "laser.segmentation.break_distance=0.3"};
  const NavigatorConfig config = vsnav::navigation::apply_overrides(NavigatorConfig{}, sets);
  EXPECT_DOUBLE_EQ(config.avoidance.envelopes.d0, 0.7);
  EXPECT_EQ(config.servo.law, "pbvs");
  EXPECT_DOUBLE_EQ(config.laser.segmentation.break_distance, 0.3);
  const std::vector<std::string> no_equals{"avoidance.d0"};
  expect_config_error([&] { vsnav::navigation::apply_overrides(NavigatorConfig{}, no_equals); }, "--set",
                      "key.path=value");
  const std::vector<std::string> out_of_range{"avoidance.d_plus=0.5"};
  expect_config_error([&] { vsnav::navigation::apply_overrides(NavigatorConfig{}, out_of_range); },
                      "navigator.avoidance.d_plus", "");
}

TEST(NavigatorConfig, EveryListedKeyIsKnownToSetParameter) {
  for (const std::string& key : vsnav::navigation::navigator_parameter_keys()) {
    NavigatorConfig config;
    try {
      vsnav::navigation::set_parameter(config, key, "1");
    } catch (const ConfigError& error) {
      EXPECT_THAT(error.what(), ::testing::Not(HasSubstr("unknown parameter"))) << key;
    }
  }
}

TEST(NavigatorConfig, FilesNameThemselvesInErrors) {
  const auto file = std::filesystem::temp_directory_path() / "vsnav_navigator_config_test.yaml";
  {
    std::ofstream out(file);
    out << "avoidance:\n  d0: 0.1\n";
  }
  expect_config_error([&] { vsnav::navigation::load_navigator_config(file); }, "navigator.avoidance.d0",
                      file.string());
  std::filesystem::remove(file);
  EXPECT_THROW(vsnav::navigation::load_navigator_config(file), vsnav::InputError);
}

TEST(NavigationMethod, EachNameChangesItsOnePart) {
  const NavigatorConfig full;
  EXPECT_EQ(vsnav::navigation::navigation_method_names().size(), 7u);
  EXPECT_FALSE(vsnav::navigation::with_method(full, "no-avoidance").avoidance.enabled);
  EXPECT_FALSE(vsnav::navigation::with_method(full, "no-loss-handling").memory.loss_handling);
  EXPECT_EQ(vsnav::navigation::with_method(full, "straight-line").avoidance.deactivation,
            vsnav::navigation::DeactivationRule::straight_line);
  EXPECT_EQ(vsnav::navigation::with_method(full, "potential-field").avoidance.method,
            vsnav::navigation::AvoidanceMethod::potential_field);
  EXPECT_TRUE(vsnav::navigation::with_method(full, "stop-at-each-key").route.dock_at_each_key);
  NavigatorConfig tracking = full;
  tracking.tracking.enabled = true;
  EXPECT_FALSE(vsnav::navigation::with_method(tracking, "static-obstacles").tracking.enabled);
  EXPECT_TRUE(vsnav::navigation::with_method(tracking, "full").tracking.enabled);
  EXPECT_FALSE(vsnav::navigation::with_method(full, "full").route.dock_at_each_key);
  EXPECT_TRUE(vsnav::navigation::with_method(full, "full").avoidance.enabled);
  for (const std::string& name : vsnav::navigation::navigation_method_names()) {
    EXPECT_NO_THROW(vsnav::navigation::validate(vsnav::navigation::with_method(full, name))) << name;
  }
  expect_config_error([&] { vsnav::navigation::with_method(full, "teleport"); }, "method", "no-avoidance");
}

}  // namespace
