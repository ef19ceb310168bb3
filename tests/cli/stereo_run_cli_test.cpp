// `vsnav run` with stereo visual odometry as the motion source, as a user selects it: on a scenario with a
// stereo pair it runs and reports its fallbacks; without one it is refused with the key to fix.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/run_vsnav.hpp"

namespace {

using ::testing::HasSubstr;
using vsnav::testutil::run_vsnav;

const std::string kShortMission = std::string("'") + VSNAV_TEST_DATA_DIR + "/short_mission.yaml'";

TEST(StereoRunCommand, RunsOnAStereoPairAndCountsItsFallbacks) {
  // The first 4 s of the short mission (the whole of it takes 15 s of the suite's time): the mission times
  // out (exit 1), with every file written and the stereo summary printed.
  const auto out = std::filesystem::temp_directory_path() / "vsnav_stereo_run_cli";
  std::filesystem::remove_all(out);
  const auto outcome = run_vsnav("run " + kShortMission + " --set 'sensors={stereo: {baseline: 0.12}}' " +
                                 "--set mission.timeout_s=4 --set navigator.motion=stereo --quiet --out '" +
                                 out.string() + "'");
  ASSERT_EQ(outcome.exit_code, 1) << outcome.output;
  EXPECT_THAT(outcome.output, HasSubstr("longer than mission.timeout_s"));
  EXPECT_THAT(outcome.output, HasSubstr("motion: stereo visual odometry"));
  std::ifstream in(out / "metrics.json");
  const nlohmann::json metrics = nlohmann::json::parse(in);
  ASSERT_TRUE(metrics.contains("stereo_fallbacks"));
  EXPECT_GE(metrics["stereo_fallbacks"].get<int>(), 0);
  std::filesystem::remove_all(out);
}

TEST(StereoRunCommand, StereoWithoutAStereoPairIsABadInputThatSaysWhatToAdd) {
  const auto outcome = run_vsnav("run " + kShortMission + " --set navigator.motion=stereo --quiet --out '" +
                                 (std::filesystem::temp_directory_path() / "vsnav_stereo_run_cli_refused").string() +
                                 "'");
  EXPECT_EQ(outcome.exit_code, 2) << outcome.output;
  EXPECT_THAT(outcome.output, HasSubstr("navigator.motion"));
  EXPECT_THAT(outcome.output, HasSubstr("sensors: {stereo: {baseline"));
}

TEST(StereoRunCommand, AStereoParameterOutOfRangeNamesItsKey) {
  const auto outcome = run_vsnav("run " + kShortMission + " --set navigator.stereo.ransac.min_inliers=2 --quiet");
  EXPECT_EQ(outcome.exit_code, 2) << outcome.output;
  EXPECT_THAT(outcome.output, HasSubstr("navigator.stereo.ransac.min_inliers"));
}

}  // namespace
