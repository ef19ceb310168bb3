#include "vsnav/report/mission_plot.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <optional>
#include <string>
#include <vector>

#include "mission_trace.hpp"
#include "vsnav/report/world_plot.hpp"

namespace vsnav::report {
namespace {

using ::testing::HasSubstr;

sim::Scenario small_scenario() {
  sim::Scenario scenario;
  scenario.name = "plot_test";
  scenario.world.walls = {{{-1.0, -2.0}, {4.0, -2.0}, {4.0, 2.0}, {-1.0, 2.0}, {-1.0, -2.0}}};
  scenario.mission.goal = {1.43, 0.04, 0.0};
  return scenario;
}

// Pixels of the PNG within a few levels of `color` (BGR as OpenCV reads it).
int count_pixels(const cv::Mat& image, const Color& color) {
  int n = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
      n += std::abs(p[2] - color.r * 255) < 6 && std::abs(p[1] - color.g * 255) < 6 &&
                   std::abs(p[0] - color.b * 255) < 6
               ? 1
               : 0;
    }
  }
  return n;
}

class MissionPlot : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() /
                 ("vsnav_mission_plot_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }
  std::filesystem::path directory_;
};

TEST_F(MissionPlot, GivesEachBehaviourItsOwnColourAndKeepsOrangeForEstimates) {
  const auto ticks = testtrace::mission_ticks();
  const Color recognition = behavior_color(ticks, "recognition");
  const Color driving = behavior_color(ticks, "goal-driven");
  const Color avoidance = behavior_color(ticks, "avoidance");
  const auto same = [](const Color& a, const Color& b) { return a.r == b.r && a.g == b.g && a.b == b.b; };
  EXPECT_FALSE(same(recognition, driving));
  EXPECT_FALSE(same(driving, avoidance));
  EXPECT_FALSE(same(recognition, avoidance));
  for (const char* name : {"recognition", "goal-driven", "avoidance", "reacquisition", "stop"}) {
    EXPECT_FALSE(same(behavior_color(ticks, name), palette(1))) << name;
  }
}

TEST_F(MissionPlot, TheMapDrawsThePathInTheBehavioursColoursAndTheSnapshotsInOrange) {
  const auto ticks = testtrace::mission_ticks();
  MissionSnapshot snapshot;
  snapshot.t = 3.0;
  snapshot.behavior = "avoidance";
  snapshot.world_T_robot = ticks[30].world_T_robot;
  snapshot.boundaries = {{{0.5, 0.3}, {0.8, 0.25}, {1.1, 0.3}}};
  snapshot.world_T_goal_estimated = geometry::Pose2{1.45, 0.05, 0.02};
  const std::vector<MissionSnapshot> snapshots{snapshot};
  save_mission_map(small_scenario(), ticks, snapshots, directory_ / "map.png");
  const cv::Mat map = cv::imread((directory_ / "map.png").string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(map.empty());
  EXPECT_GT(count_pixels(map, behavior_color(ticks, "goal-driven")), 50);
  EXPECT_GT(count_pixels(map, behavior_color(ticks, "avoidance")), 50);
  EXPECT_GT(count_pixels(map, palette(1)), 50);  // the B-spline and the estimated goal (the world has no obstacle)
  save_mission_map(small_scenario(), ticks, {}, directory_ / "bare.png");
  EXPECT_EQ(count_pixels(cv::imread((directory_ / "bare.png").string(), cv::IMREAD_COLOR), palette(1)), 0);

  save_mission_map(small_scenario(), ticks, snapshots, directory_ / "map.svg");
  std::ifstream svg(directory_ / "map.svg");
  std::stringstream text;
  text << svg.rdbuf();
  EXPECT_THAT(text.str(), HasSubstr("<svg"));
}

TEST_F(MissionPlot, APersonWhoStoodInTheWayIsACircleLabelledWithWhenTheyStoodThere) {
  const auto ticks = testtrace::mission_ticks();
  const std::vector<PersonOnMap> people{{{1.0, -0.8}, 0.25, 20.0, 26.0}};
  save_mission_map(small_scenario(), ticks, {}, directory_ / "person.png", people);
  save_mission_map(small_scenario(), ticks, {}, directory_ / "nobody.png");
  const Color magenta{0.85, 0.1, 0.6};
  const int with = count_pixels(cv::imread((directory_ / "person.png").string(), cv::IMREAD_COLOR), magenta);
  EXPECT_GT(with, 200);  // its outline (and its legend entry)
  EXPECT_EQ(count_pixels(cv::imread((directory_ / "nobody.png").string(), cv::IMREAD_COLOR), magenta), 0);
  EXPECT_EQ(person_label(people[0]), "person 20.0–26.0 s");
  EXPECT_EQ(person_label(PersonOnMap{{1.0, -0.8}, 0.25, 12.3, std::nullopt}), "person from 12.3 s");
}

TEST_F(MissionPlot, AMovingTrackIsDrawnAsItsPathWithItsVelocity) {
  const auto ticks = testtrace::mission_ticks();
  const std::vector<TrackPath> tracks{{3, {{0.5, -1.0}, {0.6, -0.5}, {0.7, 0.0}}, {0.2, 1.0}}};
  save_mission_map(small_scenario(), ticks, {}, directory_ / "track.png", {}, tracks);
  save_mission_map(small_scenario(), ticks, {}, directory_ / "none.png");
  const int with = count_pixels(cv::imread((directory_ / "track.png").string(), cv::IMREAD_COLOR), kPersonColor);
  EXPECT_GT(with, 100);  // its dotted path, its arrow, its label and its legend entry
  EXPECT_EQ(count_pixels(cv::imread((directory_ / "none.png").string(), cv::IMREAD_COLOR), kPersonColor), 0);
}

TEST_F(MissionPlot, ARoutesSwitchIsMarkedWhereTheLegChanged) {
  auto ticks = testtrace::mission_ticks();
  save_mission_map(small_scenario(), ticks, {}, directory_ / "one_goal.png");
  for (std::size_t i = ticks.size() / 2; i < ticks.size(); ++i) {
    ticks[i].leg = 1;
  }
  save_mission_map(small_scenario(), ticks, {}, directory_ / "route.png");
  const int with = count_pixels(cv::imread((directory_ / "route.png").string(), cv::IMREAD_COLOR), kRouteColor);
  EXPECT_GT(with, 40);  // the triangle (and its legend entry)
  EXPECT_EQ(count_pixels(cv::imread((directory_ / "one_goal.png").string(), cv::IMREAD_COLOR), kRouteColor), 0);
}

TEST_F(MissionPlot, TheTimeSeriesIsWritten) {
  const auto ticks = testtrace::mission_ticks();
  save_mission_timeseries(ticks, directory_ / "timeseries.png");
  const cv::Mat plot = cv::imread((directory_ / "timeseries.png").string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(plot.empty());
  EXPECT_EQ(plot.cols, 1000);
  EXPECT_EQ(plot.rows, 1250);
  EXPECT_GT(count_pixels(plot, behavior_color(ticks, "reacquisition")), 20);
  EXPECT_GT(count_pixels(plot, palette(2)), 100);  // the visual error on the tracked target (and 'goal-driven')
}

}  // namespace
}  // namespace vsnav::report
