#include "vsnav/experiments/mission_recorder.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "vsnav/experiments/mission_setup.hpp"
#include "vsnav/geometry/cubic_bspline.hpp"
#include "vsnav/laser/obstacle_model.hpp"
#include "vsnav/report/trajectory_csv.hpp"

namespace vsnav::experiments {
namespace {

const vision::Quad kReference{Eigen::Vector2d(300, 100), Eigen::Vector2d(340, 100), Eigen::Vector2d(340, 150),
                              Eigen::Vector2d(300, 150)};

vision::Quad shifted(const vision::Quad& quad, const Eigen::Vector2d& by) {
  vision::Quad out = quad;
  for (Eigen::Vector2d& corner : out) {
    corner += by;
  }
  return out;
}

TEST(MissionTick, TakesThePoseFromTheTruthAndTheEstimateFromTheOdometryPutAtTheStart) {
  navigation::TickReport report;
  report.stamp = 2.5;
  report.odom_T_robot = {1.0, 0.2, 0.1};
  report.command = {0.3, -0.2};
  report.behavior = navigation::Behavior::goal_driven;
  report.lambda = 0.25;
  sim::GroundTruth truth;
  truth.world_T_robot = {3.05, 0.4, 0.12};
  truth.clearance = 0.7;
  const geometry::Pose2 start{2.0, 0.1, 0.05};
  const report::MissionTick tick = mission_tick(report, truth, start, kReference, false);
  EXPECT_EQ(tick.t, 2.5);
  EXPECT_EQ(tick.world_T_robot.x, 3.05);
  const geometry::Pose2 expected = start * report.odom_T_robot;
  EXPECT_NEAR(tick.world_T_robot_estimated.x, expected.x, 1e-12);
  EXPECT_NEAR(tick.world_T_robot_estimated.theta, 0.15, 1e-12);
  EXPECT_EQ(tick.v, 0.3);
  EXPECT_EQ(tick.omega, -0.2);
  EXPECT_EQ(tick.behavior, "goal-driven");
  EXPECT_EQ(tick.lambda, 0.25);
  EXPECT_EQ(tick.clearance, 0.7);
}

TEST(MissionTick, MeasuresTheVisualErrorInPixelsOnTheTrackedOrTheVirtualCorners) {
  navigation::TickReport report;
  report.target = navigation::TargetState::visible;
  report.visible_corners = shifted(kReference, {3.0, 4.0});
  EXPECT_NEAR(mission_tick(report, {}, {}, kReference, false).visual_error_px, 5.0, 1e-12);
  report.target = navigation::TargetState::estimated;
  report.visible_corners.reset();
  report.virtual_corners = shifted(kReference, {-6.0, 8.0});
  const report::MissionTick estimated = mission_tick(report, {}, {}, kReference, true);
  EXPECT_NEAR(estimated.visual_error_px, 10.0, 1e-12);
  EXPECT_EQ(estimated.target, report::TargetState::estimated);
}

TEST(MissionTick, AnAbsentTargetIsUnseenBeforeItWasTrackedAndLostAfter) {
  navigation::TickReport report;
  report.target = navigation::TargetState::absent;
  const report::MissionTick before = mission_tick(report, {}, {}, kReference, false);
  EXPECT_EQ(before.target, report::TargetState::unseen);
  EXPECT_TRUE(std::isnan(before.visual_error_px));
  EXPECT_EQ(mission_tick(report, {}, {}, kReference, true).target, report::TargetState::lost);
}

TEST(MissionSnapshot, DrawsTheAvoidedObstaclesBSplineWhereItIsInTheWorld) {
  const std::vector<Eigen::Vector2d> through{{1.0, -0.5}, {1.2, 0.0}, {1.1, 0.6}, {0.8, 1.0}};
  const geometry::CubicBSpline spline(through);
  navigation::TickReport report;
  report.obstacle_boundaries.emplace_back();
  laser::de_boor_points(spline, report.obstacle_boundaries.back());
  report.obstacle_boundaries.push_back({{5.0, 5.0}, {6.0, 5.0}});  // a wall, not the one avoided
  report.avoided_obstacle = 0;
  report.target = navigation::TargetState::estimated;
  report.goal_T_robot = geometry::Pose2{-2.0, 0.1, 0.05};
  sim::GroundTruth truth;
  truth.world_T_robot = {3.0, 1.0, 0.4};
  const report::MissionSnapshot snapshot = mission_snapshot(report, truth);
  ASSERT_EQ(snapshot.boundaries.size(), 1u);
  EXPECT_GT(snapshot.boundaries[0].size(), 20u);
  for (const Eigen::Vector2d& world_point : snapshot.boundaries[0]) {
    const Eigen::Vector2d robot_point = truth.world_T_robot.inverse() * world_point;
    EXPECT_NEAR(spline.project(robot_point).signed_distance, 0.0, 1e-9);  // on the curve, not merely near it
  }
  EXPECT_NEAR((snapshot.boundaries[0].front() - truth.world_T_robot * through.front()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((snapshot.boundaries[0].back() - truth.world_T_robot * through.back()).norm(), 0.0, 1e-12);
  ASSERT_TRUE(snapshot.world_T_goal_estimated.has_value());
  const geometry::Pose2 back = snapshot.world_T_goal_estimated->inverse() * truth.world_T_robot;  // goal_T_robot
  EXPECT_NEAR(back.x, -2.0, 1e-12);
  EXPECT_NEAR(back.theta, 0.05, 1e-12);
  report.avoided_obstacle.reset();
  report.target = navigation::TargetState::visible;
  const report::MissionSnapshot plain = mission_snapshot(report, truth);
  EXPECT_TRUE(plain.boundaries.empty());  // nothing avoided, no collision predicted
  EXPECT_FALSE(plain.world_T_goal_estimated.has_value());  // the target is in sight
}

TEST(MissionRecorder, ItsMetricsAgreeWithTheMissionLoopsOutcomeAndItsTrajectoryFile) {
  const auto out = std::filesystem::temp_directory_path() / "vsnav_mission_recorder_test";
  std::filesystem::remove_all(out);
  const MissionSetup setup = load_mission_setup(std::string(VSNAV_TEST_DATA_DIR) + "/short_mission.yaml");
  MissionRecorder recorder(setup.scenario, {out, false});
  const MissionOutcome outcome = run_mission(setup.scenario, 3, setup.config,
                                             [&](const auto& tick, const auto& truth, const auto& frame) { recorder.observe(tick, truth, frame); });
  const report::MissionMetrics metrics = recorder.finish(outcome, 3, setup.method);
  EXPECT_EQ(metrics.success, outcome.result == MissionResult::success);
  EXPECT_NEAR(metrics.final_position_error_m, outcome.final_position_error_m, 1e-12);
  EXPECT_NEAR(metrics.final_heading_error_deg, outcome.final_heading_error_deg, 1e-9);
  EXPECT_NEAR(metrics.duration_s, outcome.duration_s, 1e-9);
  EXPECT_EQ(metrics.reacquisitions, outcome.reacquisitions);
  EXPECT_EQ(metrics.stops_for_recognition, outcome.stops_for_recognition);
  EXPECT_EQ(static_cast<int>(recorder.ticks().size()), outcome.ticks);
  EXPECT_EQ(report::read_trajectory_csv(out / "trajectory.csv").size(), recorder.ticks().size());
  ASSERT_TRUE(metrics.shortest_path_m.has_value());
  EXPECT_NEAR(*metrics.shortest_path_m, std::hypot(1.4, 0.1), 1e-9);  // nothing in the way
  // The triangle inequality: the path reaches within the final error of the goal.
  EXPECT_GE(metrics.path_length_m, *metrics.shortest_path_m - metrics.final_position_error_m - 1e-9);
  EXPECT_NEAR(*metrics.path_length_ratio, metrics.path_length_m / *metrics.shortest_path_m, 1e-12);
  std::filesystem::remove_all(out);
}

TEST(MissionRecorder, KeepsWhereAndWhenEachPersonStoodInTheWay) {
  MissionSetup setup = load_mission_setup(std::string(VSNAV_TEST_DATA_DIR) + "/short_mission.yaml");
  setup.scenario.mission.timeout_s = 5.0;
  vsnav::sim::PersonAppears leaves;
  leaves.at_s = 1.0;
  leaves.leave_s = 2.5;
  leaves.distance = 0.9;
  vsnav::sim::PersonAppears stays;
  stays.at_s = 3.0;
  stays.distance = 1.5;
  stays.radius = 0.3;
  setup.scenario.faults.person = {leaves, stays};
  MissionRecorder recorder(setup.scenario, {});
  const MissionOutcome outcome =
      run_mission(setup.scenario, 3, setup.config, [&](const auto& tick, const auto& truth, const auto& frame) {
        recorder.observe(tick, truth, frame);
      });
  recorder.finish(outcome, 3, setup.method);
  const auto& people = recorder.people();
  ASSERT_EQ(people.size(), 2u);
  const double tick = 1.0 / 15.0;
  EXPECT_NEAR(people[0].from_s, 1.0, tick);
  ASSERT_TRUE(people[0].to_s.has_value());
  EXPECT_NEAR(*people[0].to_s, 2.5, tick);
  EXPECT_DOUBLE_EQ(people[0].radius, 0.25);
  EXPECT_NEAR(people[1].from_s, 3.0, tick);
  EXPECT_FALSE(people[1].to_s.has_value());  // still there at the end
  EXPECT_DOUBLE_EQ(people[1].radius, 0.3);
  // Where the simulator put them: `distance` ahead of the robot when they came.
  for (std::size_t i = 0; i < people.size(); ++i) {
    const auto at = std::find_if(recorder.ticks().begin(), recorder.ticks().end(),
                                 [&](const auto& t) { return t.t >= people[i].from_s - 1e-9; });
    ASSERT_NE(at, recorder.ticks().end());
    const double distance = i == 0 ? 0.9 : 1.5;
    EXPECT_NEAR((people[i].center - at->world_T_robot.translation()).norm(), distance, 1e-9) << i;
  }
}

// A picture no renderer makes of a world: a horizontal ramp with a vertical one added, 40 grey levels brighter
// from one tick to the next (three levels in turn).
cv::Mat sensor_image(int tick) {
  cv::Mat image(480, 640, CV_8UC1);
  for (int v = 0; v < image.rows; ++v) {
    for (int u = 0; u < image.cols; ++u) {
      image.at<std::uint8_t>(v, u) =
          static_cast<std::uint8_t>((u * 120) / image.cols + (v * 20) / image.rows + 40 * (tick % 3));
    }
  }
  return image;
}

TEST(MissionRecorder, TheCameraVideoShowsTheImageTheNavigatorSawWithTheTargetDrawnOnIt) {
  const auto out = std::filesystem::temp_directory_path() / "vsnav_mission_recorder_video_test";
  std::filesystem::remove_all(out);
  const MissionSetup setup = load_mission_setup(std::string(VSNAV_TEST_DATA_DIR) + "/short_mission.yaml");
  constexpr int kTicks = 6;
  {
    MissionRecorder recorder(setup.scenario, {out, true});
    for (int i = 0; i < kTicks; ++i) {
      navigation::TickReport tick;
      tick.stamp = i / setup.scenario.sensors.camera.rate_hz;
      tick.behavior = navigation::Behavior::goal_driven;
      tick.target = navigation::TargetState::visible;
      tick.visible_corners = kReference;
      navigation::SensorFrame frame;
      frame.stamp = tick.stamp;
      if (i != kTicks - 1) {  // the last tick has no image: the video holds the previous one
        frame.image = sensor_image(i);
      }
      recorder.observe(tick, {}, frame);
    }
    MissionOutcome outcome;
    outcome.ticks = kTicks;
    recorder.finish(outcome, 1, setup.method);
  }
  cv::VideoCapture capture((out / "camera.mp4").string());
  ASSERT_TRUE(capture.isOpened());
  EXPECT_EQ(static_cast<int>(capture.get(cv::CAP_PROP_FRAME_COUNT)), kTicks);
  cv::Mat decoded;
  for (int i = 0; i < kTicks; ++i) {
    ASSERT_TRUE(capture.read(decoded));
    cv::Mat grey;
    cv::cvtColor(decoded, grey, cv::COLOR_BGR2GRAY);
    // Away from the drawn target and the caption band the frame is this tick's sensor image, to the codec's
    // error (measured: 2 grey levels, mostly the YUV conversion's bias), not the previous or the next one (40
    // levels off).
    const cv::Rect plain(20, 200, 600, 200);
    cv::Mat difference;
    cv::absdiff(grey(plain), sensor_image(std::min(i, kTicks - 2))(plain), difference);
    EXPECT_LT(cv::mean(difference)[0], 6.0) << "frame " << i;
    // The tracked target's top edge (y = 100) is drawn in green.
    const cv::Vec3b edge = decoded.at<cv::Vec3b>(100, 320);
    EXPECT_GT(edge[1], edge[0] + 60) << "frame " << i;
    EXPECT_GT(edge[1], edge[2] + 60) << "frame " << i;
  }
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace vsnav::experiments
