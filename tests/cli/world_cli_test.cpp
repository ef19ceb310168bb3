// `vsnav world` run as a user would: files written, exit codes, messages naming the bad key.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "support/run_vsnav.hpp"

namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using vsnav::testutil::run_vsnav;

const std::string kScenario = R"(name: cli_world
world:
  walls: [[[-1, -3], [9, -3], [9, 3], [-1, 3], [-1, -3]]]
  posters: [{id: goal, image: procedural:7, center: [9.0, 0.0, 1.25], facing_deg: 180}]
  obstacles: [{box: {center: [4.5, 0.1], size: [0.6, 1.0], height: 0.6}}]
robot: {start: {x: 0.0, y: 0.0, heading_deg: 5}}
mission: {landmark: goal, goal: {x: 6.8, y: 0.0}}
)";

class WorldCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() /
                 ("vsnav_world_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(directory_);
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }

  std::string write(const std::string& name, const std::string& text) const {
    const auto path = directory_ / name;
    std::ofstream(path) << text;
    return "'" + path.string() + "'";
  }
  std::string path(const std::string& name) const { return (directory_ / name).string(); }

  std::filesystem::path directory_;
};

TEST_F(WorldCommand, DrawsTheMapOfAScenario) {
  const auto outcome = run_vsnav("world " + write("s.yaml", kScenario) + " --out '" + path("map.png") + "'");
  EXPECT_EQ(outcome.exit_code, 0) << outcome.output;
  const cv::Mat map = cv::imread(path("map.png"));
  EXPECT_FALSE(map.empty());
}

// kScenario as a route: a key view past the box on its left, then the goal.
std::string route_scenario() {
  std::string text = kScenario;
  const std::string mission = "mission: {landmark: goal, goal: {x: 6.8, y: 0.0}}";
  text.replace(text.find(mission), mission.size(),
               "mission:\n  route:\n    - {landmark: goal, goal: {x: 3.0, y: 1.5, heading_deg: -10}}\n"
               "    - {landmark: goal, goal: {x: 6.8, y: 0.0}}");
  return text;
}

TEST_F(WorldCommand, DrawsARoutesKeyViews) {
  ASSERT_EQ(run_vsnav("world " + write("route.yaml", route_scenario()) + " --out '" + path("route.png") + "'").exit_code,
            0);
  ASSERT_EQ(run_vsnav("world " + write("s.yaml", kScenario) + " --out '" + path("map.png") + "'").exit_code, 0);
  const cv::Mat route = cv::imread(path("route.png"));
  const cv::Mat single = cv::imread(path("map.png"));
  ASSERT_EQ(route.size(), single.size());
  cv::Mat difference;
  cv::absdiff(route, single, difference);
  EXPECT_GT(cv::countNonZero(difference.reshape(1)), 500);  // the key view's disc, arrow, number and legend entry
}

TEST_F(WorldCommand, RendersTheCameraViewAtARobotPose) {
  const auto outcome =
      run_vsnav("world " + write("s.yaml", kScenario) + " --camera-at 1,0.2,10 --out '" + path("view.png") + "'");
  EXPECT_EQ(outcome.exit_code, 0) << outcome.output;
  const cv::Mat view = cv::imread(path("view.png"), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(view.empty());
  EXPECT_EQ(view.cols, 640);
  EXPECT_EQ(view.rows, 480);
  EXPECT_EQ(view.channels(), 1);
}

TEST_F(WorldCommand, PlotsALaserScanFromTheStart) {
  const auto outcome = run_vsnav("world " + write("s.yaml", kScenario) + " --scan-at start --out '" + path("scan.svg") + "'");
  EXPECT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_GT(std::filesystem::file_size(path("scan.svg")), 1000u);
}

TEST_F(WorldCommand, AnUnknownKeyIsExit2WithItsPath) {
  std::string text = kScenario;
  text.replace(text.find("height: 0.6"), 11, "height: 0.6, colour: red");
  const auto outcome = run_vsnav("world " + write("bad.yaml", text));
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_THAT(outcome.output, HasSubstr("world.obstacles[0].box.colour"));
  EXPECT_THAT(outcome.output, HasSubstr("unknown key"));
  EXPECT_THAT(outcome.output, HasSubstr("bad.yaml"));
}

TEST_F(WorldCommand, ARobotInsideAnObstacleIsExit2WithItsPath) {
  std::string text = kScenario;
  text.replace(text.find("x: 0.0, y: 0.0"), 14, "x: 4.5, y: 0.0");
  const auto outcome = run_vsnav("world " + write("bad.yaml", text));
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_THAT(outcome.output, HasSubstr("robot.start"));
  EXPECT_THAT(outcome.output, Not(HasSubstr("internal error")));
}

TEST_F(WorldCommand, AMissingFileOrABadPoseIsExit2) {
  EXPECT_EQ(run_vsnav("world '" + path("none.yaml") + "'").exit_code, 2);
  const auto outcome = run_vsnav("world " + write("s.yaml", kScenario) + " --camera-at 1,2");
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_THAT(outcome.output, HasSubstr("X,Y,HEADING_DEG"));
  const auto both = run_vsnav("world " + write("s.yaml", kScenario) + " --camera-at start --scan-at start");
  EXPECT_EQ(both.exit_code, 2);
}

TEST_F(WorldCommand, SavesARandomScenarioThatLoadsAgain) {
  const auto outcome = run_vsnav("world --random 7 --save-scenario '" + path("random.yaml") + "' --out '" +
                                 path("map.png") + "'");
  EXPECT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_TRUE(std::filesystem::exists(path("map.png")));
  const auto again = run_vsnav("world '" + path("random.yaml") + "' --camera-at goal --out '" + path("view.png") + "'");
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(run_vsnav("world").exit_code, 2);  // neither a file nor --random
}

TEST_F(WorldCommand, SavesAnIndoorScenarioOfTheLayoutAsked) {
  const auto outcome = run_vsnav("world --random 3 --layout doorway --save-scenario '" + path("door.yaml") +
                                 "' --out '" + path("door.png") + "'");
  EXPECT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_NE(outcome.output.find("doorway_3"), std::string::npos) << outcome.output;
  EXPECT_TRUE(std::filesystem::exists(path("door.png")));
  const auto again = run_vsnav("world '" + path("door.yaml") + "' --out '" + path("again.png") + "'");
  EXPECT_EQ(again.exit_code, 0) << again.output;
  const auto unknown = run_vsnav("world --random 3 --layout hallway --out '" + path("x.png") + "'");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.output.find("corridor, doorway, office"), std::string::npos) << unknown.output;
  EXPECT_EQ(run_vsnav("world '" + path("door.yaml") + "' --layout office").exit_code, 2);  // --layout needs --random
}

TEST_F(WorldCommand, HelpExplainsTheModes) {
  const auto outcome = run_vsnav("world --help");
  EXPECT_EQ(outcome.exit_code, 0);
  EXPECT_THAT(outcome.output, HasSubstr("--camera-at"));
  EXPECT_THAT(outcome.output, HasSubstr("--scan-at"));
  EXPECT_THAT(outcome.output, HasSubstr("HEADING_DEG"));
}

}  // namespace
