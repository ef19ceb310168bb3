// `vsnav run` as a user runs it: the files it writes, its exit codes, its messages on bad input. The missions
// are short (tests/data/short_mission.yaml: 1.4 m in a small room) so that the suite stays fast.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>
#include <string>

#include "support/run_vsnav.hpp"

namespace {

using ::testing::HasSubstr;
using vsnav::testutil::run_vsnav;

const std::string kShortMission = std::string("'") + VSNAV_TEST_DATA_DIR + "/short_mission.yaml'";

std::string contents(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class RunCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() /
                 ("vsnav_run_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(directory_);
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }

  std::string out(const std::string& name = "out") const { return "'" + (directory_ / name).string() + "'"; }
  std::filesystem::path file(const std::string& name, const std::string& folder = "out") const {
    return directory_ / folder / name;
  }

  std::filesystem::path directory_;
};

TEST_F(RunCommand, AShortMissionSucceedsAndWritesEveryOutput) {
  const auto outcome = run_vsnav("run " + kShortMission + " --quiet --out " + out());
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  for (const char* name : {"metrics.json", "trajectory.csv", "map.png", "map.svg", "timeseries.png", "report.html"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(file(name))) << name;
  }
  const auto metrics = nlohmann::json::parse(contents(file("metrics.json")));
  EXPECT_TRUE(metrics["success"].get<bool>());
  EXPECT_FALSE(metrics["collided"].get<bool>());
  EXPECT_EQ(metrics["scenario"], "short_mission");
  EXPECT_EQ(metrics["method"], "full");
  EXPECT_LT(metrics["final_position_error_m"].get<double>(), 0.1);
  EXPECT_GE(metrics["path_length_ratio"].get<double>(), 0.9);
  EXPECT_THAT(outcome.output, HasSubstr("SUCCESS"));
  EXPECT_THAT(outcome.output, HasSubstr("real-time factor"));
  EXPECT_THAT(contents(file("report.html")), HasSubstr("<img src=\"map.svg\""));
}

TEST_F(RunCommand, ARouteWritesItsLegsToMetricsJson) {
  const auto outcome =
      run_vsnav("run '" + std::string(VSNAV_TEST_DATA_DIR) + "/short_route.yaml' --quiet --out " + out());
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const auto metrics = nlohmann::json::parse(contents(file("metrics.json")));
  EXPECT_TRUE(metrics["success"].get<bool>());
  EXPECT_EQ(metrics["legs"], 2);
  EXPECT_EQ(metrics["legs_completed"], 2);
  EXPECT_EQ(metrics["stops_between_legs"], 0);
  ASSERT_EQ(metrics["leg_records"].size(), 2u);
  EXPECT_LT(metrics["leg_records"][0]["switch_error_m"].get<double>(), 0.3);  // passed within route.pass_tolerance
  EXPECT_GT(metrics["leg_records"][1]["time_s"].get<double>(), 0.0);
  EXPECT_LT(metrics["final_position_error_m"].get<double>(), 0.03);
}

TEST_F(RunCommand, TheSameSeedWritesTheSameTrajectory) {
  ASSERT_EQ(run_vsnav("run " + kShortMission + " --quiet --seed 4 --out " + out("a")).exit_code, 0);
  ASSERT_EQ(run_vsnav("run " + kShortMission + " --quiet --seed 4 --out " + out("b")).exit_code, 0);
  const std::string a = contents(file("trajectory.csv", "a"));
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, contents(file("trajectory.csv", "b")));
}

TEST_F(RunCommand, AMissionThatRunsOutOfTimeIsExit1WithTheReason) {
  // --set before the scenario: each --set takes one KEY=VALUE, the scenario stays the positional argument.
  const auto outcome = run_vsnav("run --set mission.timeout_s=1 --set robot.max_speed=0.3 " + kShortMission +
                                 " --quiet --out " + out());
  EXPECT_EQ(outcome.exit_code, 1) << outcome.output;
  EXPECT_THAT(outcome.output, HasSubstr("FAILED"));
  const auto metrics = nlohmann::json::parse(contents(file("metrics.json")));
  EXPECT_FALSE(metrics["success"].get<bool>());
  EXPECT_THAT(metrics["failure_reason"].get<std::string>(), HasSubstr("timed-out"));
}

TEST_F(RunCommand, WritesTheCameraVideoWithOneFramePerTick) {
  const auto outcome =
      run_vsnav("run " + kShortMission + " --quiet --video --set mission.timeout_s=2 --out " + out());
  ASSERT_EQ(outcome.exit_code, 1) << outcome.output;  // stopped by the timeout: a short video
  cv::VideoCapture video(file("camera.mp4").string());
  ASSERT_TRUE(video.isOpened());
  const std::string csv = contents(file("trajectory.csv"));
  const auto ticks = std::count(csv.begin(), csv.end(), '\n') - 1;
  EXPECT_EQ(static_cast<long>(video.get(cv::CAP_PROP_FRAME_COUNT)), ticks);
  EXPECT_EQ(static_cast<int>(video.get(cv::CAP_PROP_FRAME_WIDTH)), 640);
  EXPECT_THAT(contents(file("report.html")), HasSubstr("<video controls src=\"camera.mp4\""));
}

TEST_F(RunCommand, ABadScenarioKeyIsExit2NamingTheKeyPath) {
  const auto outcome = run_vsnav("run " + kShortMission + " --set world.posters[0].facing_deg=90 --out " + out());
  EXPECT_EQ(outcome.exit_code, 2) << outcome.output;
  EXPECT_THAT(outcome.output, HasSubstr("world.posters[0].facing_deg"));
  const auto unknown = run_vsnav("run " + kShortMission + " --set robot.colour=red --out " + out());
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_THAT(unknown.output, HasSubstr("robot.colour"));
}

TEST_F(RunCommand, BadOptionsAreExit2WithAMessage) {
  const auto missing = run_vsnav("run no_such_scenario.yaml --out " + out());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.output, HasSubstr("no scenario file 'no_such_scenario.yaml'"));
  EXPECT_THAT(missing.output, HasSubstr("share/vsnav/scenarios"));  // where installed scenarios are looked for
  const auto method = run_vsnav("run " + kShortMission + " --method teleport --out " + out());
  EXPECT_EQ(method.exit_code, 2);
  EXPECT_THAT(method.output, HasSubstr("straight-line"));
  const auto setting = run_vsnav("run " + kShortMission + " --set mission.timeout_s --out " + out());
  EXPECT_EQ(setting.exit_code, 2);
  EXPECT_THAT(setting.output, HasSubstr("KEY=VALUE"));
}

TEST_F(RunCommand, ABadNavigatorParameterIsExit2NamingItInASettingOrAConfigFile) {
  const auto setting = run_vsnav("run " + kShortMission + " --set avoidance.bogus=1 --out " + out());
  EXPECT_EQ(setting.exit_code, 2) << setting.output;
  EXPECT_THAT(setting.output, HasSubstr("avoidance.bogus"));
  const auto config = directory_ / "navigator.yaml";
  std::ofstream(config) << "avoidance: {linear_velocity: -1}\n";
  const auto from_file = run_vsnav("run " + kShortMission + " --config '" + config.string() + "' --out " + out());
  EXPECT_EQ(from_file.exit_code, 2) << from_file.output;
  EXPECT_THAT(from_file.output, HasSubstr("linear_velocity"));
}

TEST_F(RunCommand, HelpNamesTheOutputsAndTheExitCodes) {
  const auto outcome = run_vsnav("run --help");
  EXPECT_EQ(outcome.exit_code, 0);
  EXPECT_THAT(outcome.output, HasSubstr("metrics.json"));
  EXPECT_THAT(outcome.output, HasSubstr("1 mission failed"));
}

}  // namespace
