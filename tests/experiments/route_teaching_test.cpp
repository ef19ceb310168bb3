// Issue #22 item 3: `vsnav teach` in the simulator. The teach drive of scenarios/route_two_rooms.yaml gives key views
// of the sign and of the goal poster whose corners, found by the robot's tracker from the posters' own pictures, are
// the simulator's true corners to within a pixel; the relative poses are the odometry's; the route repeats, with the
// bin the teach drive did not see.

#include "vsnav/experiments/route_teaching.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "vsnav/error.hpp"
#include "vsnav/experiments/mission.hpp"
#include "vsnav/navigation/route_folder.hpp"
#include "vsnav/sim/camera_renderer.hpp"
#include "vsnav/sim/ground_truth.hpp"

namespace vsnav::experiments {
namespace {

using ::testing::HasSubstr;

sim::Scenario scenario_file(const char* name) {
  return sim::load_scenario(std::filesystem::path(VSNAV_SCENARIOS_DIR) / name);
}

// [px] the largest distance between a key view's corners and the landmark's true corners from where it was taken.
double corner_error(const sim::Scenario& scenario, const navigation::KeyView& key, const geometry::Pose2& world_T_key) {
  const sim::Poster& poster = *scenario.world.find_poster(key.landmark);
  const auto truth = sim::poster_corners_in_image(
      poster, sim::camera_pose_on_robot(world_T_key, scenario.sensors.camera.mount), scenario.sensors.camera.pinhole());
  double largest = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_TRUE(truth[i].has_value());
    largest = std::max(largest, (key.reference_corners[i] - truth[i].value_or(Eigen::Vector2d::Zero())).norm());
  }
  return largest;
}

class TwoRoomTeach : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new sim::Scenario(scenario_file("route_two_rooms.yaml"));
    run_ = new TeachRun(teach_route(*scenario_, 1, navigator_config_for(*scenario_)));
  }
  static void TearDownTestSuite() {
    delete run_;
    delete scenario_;
  }
  static sim::Scenario* scenario_;
  static TeachRun* run_;
};
sim::Scenario* TwoRoomTeach::scenario_ = nullptr;
TeachRun* TwoRoomTeach::run_ = nullptr;

TEST_F(TwoRoomTeach, GivesAKeyViewOfTheSignAsItLeavesTheViewThenTheGoalPosterAtTheEnd) {
  const navigation::Route& route = run_->route;
  ASSERT_GE(route.key_views.size(), 2u);
  ASSERT_LE(route.key_views.size(), 4u);
  EXPECT_EQ(route.key_views.front().landmark, "sign");
  EXPECT_EQ(run_->taught.front().cause, navigation::KeyViewCause::leaving);
  EXPECT_EQ(route.key_views.back().landmark, "goal");
  EXPECT_EQ(run_->taught.back().cause, navigation::KeyViewCause::end);
  // The last key view is where the drive ended: the path's last waypoint, facing its heading.
  EXPECT_LT((run_->world_T_keys.back().translation() - Eigen::Vector2d(6.6, 0.3)).norm(), 0.02);
  EXPECT_NEAR(run_->world_T_keys.back().theta, 0.0, 0.006);
  for (const navigation::KeyView& key : route.key_views) {
    ASSERT_TRUE(key.landmark_size.has_value());
    EXPECT_NEAR(key.landmark_size->x(), 0.558, 1e-12);
  }
}

TEST_F(TwoRoomTeach, EveryKeyViewsCornersAreTheLandmarksTrueCornersWithinAPixel) {
  for (std::size_t i = 0; i < run_->route.key_views.size(); ++i) {
    EXPECT_LT(corner_error(*scenario_, run_->route.key_views[i], run_->world_T_keys[i]), 1.0) << "key view " << i;
  }
}

TEST_F(TwoRoomTeach, TheRelativePosesAreTheOdometrysWithinItsDrift) {
  geometry::Pose2 world_T_previous = scenario_->robot.start;
  for (std::size_t i = 0; i < run_->route.key_views.size(); ++i) {
    const geometry::Pose2 truth = geometry::between(world_T_previous, run_->world_T_keys[i]);
    const geometry::Pose2& taught = run_->route.key_views[i].previous_T_key;
    const double length = truth.translation().norm();
    // Wheel odometry drifts by a few per cent of the distance; a perfect copy of the truth would be a bug too.
    EXPECT_LT((taught.translation() - truth.translation()).norm(), 0.05 * length + 0.02) << "key view " << i;
    EXPECT_GT((taught.translation() - truth.translation()).norm(), 0.0) << "key view " << i;
    world_T_previous = run_->world_T_keys[i];
  }
}

TEST_F(TwoRoomTeach, TheRepeatScenarioRepeatsTheTaughtRouteRoundTheBinTheTeachDriveDidNotSee) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "vsnav_route_teaching_test";
  std::filesystem::remove_all(folder);
  navigation::save_route(run_->route, folder);
  const sim::Scenario repeat =
      repeat_scenario(*scenario_, *run_, ".", std::filesystem::path(VSNAV_SCENARIOS_DIR), folder);
  sim::save_scenario(repeat, folder / "repeat.yaml");
  const sim::Scenario loaded = sim::load_scenario(folder / "repeat.yaml");
  ASSERT_EQ(loaded.world.obstacles.size(), 1u);
  EXPECT_EQ(loaded.mission.route.size(), run_->route.key_views.size());
  EXPECT_TRUE(loaded.mission.teach_path.empty());
  const MissionOutcome outcome = run_mission(loaded, 2, navigator_config_for(loaded));
  EXPECT_EQ(outcome.result, MissionResult::success) << outcome.reason;
  EXPECT_LT(outcome.final_position_error_m, 0.03);
}

TEST_F(TwoRoomTeach, TheOdometryMapOfABagsTeachIsWrittenAndNeedsOneRecordPerKeyView) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "vsnav_odometry_teach_map";
  std::filesystem::create_directories(dir);
  std::vector<geometry::Pose2> drive;
  for (const navigation::TaughtKeyView& key : run_->taught) {
    drive.push_back(key.odom_T_robot);
  }
  save_odometry_teach_map(run_->route, run_->taught, drive, "two rooms", dir / "map.png");
  EXPECT_GT(std::filesystem::file_size(dir / "map.png"), 10000u);
  std::vector<navigation::TaughtKeyView> one_short = run_->taught;
  one_short.pop_back();
  EXPECT_THAT([&] { save_odometry_teach_map(run_->route, one_short, drive, "two rooms", dir / "short.png"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("one taught record per key view")));
  EXPECT_FALSE(std::filesystem::exists(dir / "short.png"));
  std::filesystem::remove_all(dir);
}

TEST(RouteTeaching, AScenarioWithoutATeachPathIsAConfigErrorAtItsKey) {
  sim::Scenario scenario = scenario_file("route_two_rooms.yaml");
  scenario.mission.teach_path.clear();
  try {
    teach_route(scenario, 1, navigator_config_for(scenario));
    FAIL() << "no teach path must be refused";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "mission.teach_path");
  }
}

TEST(RouteTeaching, ADriveIntoAWallSaysWhereAndWhen) {
  sim::Scenario scenario = scenario_file("route_two_rooms.yaml");
  scenario.mission.teach_path = {{{4.0, 1.5}, std::nullopt}};  // through the wall between the rooms
  EXPECT_THAT([&] { teach_route(scenario, 1, navigator_config_for(scenario)); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("touched a wall")));
}

}  // namespace
}  // namespace vsnav::experiments
