// `vsnav run` with the spherical features (issue #8 item 3) as a user sets them: the messages on bad settings.
// The closed-loop missions themselves are tests/experiments/spherical_navigation_test.cpp.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/run_vsnav.hpp"

namespace {

using ::testing::HasSubstr;
using vsnav::testutil::run_vsnav;

const std::string kScenario = std::string("'") + VSNAV_SCENARIOS_DIR + "/target_behind_camera.yaml'";

std::string out_dir(const std::string& name) {
  return "'" + (std::filesystem::temp_directory_path() / ("vsnav_spherical_run_cli_" + name)).string() + "'";
}

TEST(SphericalRunCommand, AnUnknownFeatureModelIsABadInputThatNamesTheKeyAndTheChoices) {
  const auto result = run_vsnav("run " + kScenario + " --out " + out_dir("unknown") +
                                " --set navigator.servo.features=fisheye");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_THAT(result.output, HasSubstr("navigator.servo.features"));
  EXPECT_THAT(result.output, HasSubstr("perspective or spherical"));
}

TEST(SphericalRunCommand, SphericalFeaturesWithAPoseLawAreABadInputThatNamesTheSphericalLaws) {
  const auto result = run_vsnav("run " + kScenario + " --out " + out_dir("pose_law") +
                                " --set navigator.servo.law=goal-reaching --set navigator.servo.features=spherical");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_THAT(result.output, HasSubstr("navigator.servo.features"));
  EXPECT_THAT(result.output, HasSubstr("sibvs-switching"));
}

TEST(SphericalRunCommand, AnUnknownSwitchingParameterListsTheKnownOnes) {
  const auto result = run_vsnav("run " + kScenario + " --out " + out_dir("unknown_key") +
                                " --set navigator.servo.switching.speed=1");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_THAT(result.output, HasSubstr("servo.switching.rotation_gain"));
}

}  // namespace
