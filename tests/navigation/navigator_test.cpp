#include "vsnav/navigation/navigator.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>
#include <vector>

#include "navigation_scene.hpp"
#include "test_scans.hpp"
#include "vsnav/error.hpp"

namespace {

namespace scene = vsnav::navigation::testscene;
using vsnav::navigation::Behavior;
using vsnav::navigation::Navigator;
using vsnav::navigation::NavigatorConfig;
using vsnav::navigation::SensorFrame;
using vsnav::navigation::TickReport;

// A 240° scan with nothing in range.
vsnav::laser::LaserScan empty_scan(double stamp) { return vsnav::navigation::testscans::urg_scan(stamp); }

// A frame at `stamp` with a blank image (no poster in it), odometry at rest, and a scan when `with_scan`.
SensorFrame blank_frame(double stamp, bool with_scan) {
  SensorFrame frame;
  frame.stamp = stamp;
  frame.image = cv::Mat(480, 640, CV_8UC1, cv::Scalar(90));
  frame.odom = vsnav::navigation::OdometryReading{stamp, {}, 0.0, 0.0};
  if (with_scan) {
    frame.scan = empty_scan(stamp);
  }
  return frame;
}

TEST(Navigator, SearchesByTurningInPlaceWhenTheTargetWasNeverSeen) {
  Navigator navigator(NavigatorConfig{}, scene::textured_target());
  const TickReport first = navigator.step(blank_frame(0.0, true));
  EXPECT_EQ(first.behavior, Behavior::recognize);
  EXPECT_TRUE(first.detector_ran);
  EXPECT_EQ(first.command.linear, 0.0);
  TickReport report;
  for (int k = 1; k <= 15; ++k) {
    report = navigator.step(blank_frame(k / 15.0, k % 2 == 0));
  }
  EXPECT_EQ(report.behavior, Behavior::search);
  EXPECT_EQ(report.command.linear, 0.0);
  EXPECT_NEAR(report.command.angular, NavigatorConfig{}.search.turn_rate, 1e-12);
  EXPECT_TRUE(report.detector_ran);
}

TEST(Navigator, GivesUpAfterTheSearchTimeoutWithAReason) {
  NavigatorConfig config;
  config.behavior.search_timeout = 1.0;
  Navigator navigator(config, scene::textured_target());
  int k = 0;
  while (!navigator.finished() && k < 100) {
    navigator.step(blank_frame(k / 15.0, true));
    ++k;
  }
  ASSERT_TRUE(navigator.finished());
  EXPECT_EQ(navigator.state(), vsnav::navigation::MissionState::failed);
  EXPECT_THAT(navigator.failure_reason(), ::testing::HasSubstr("not found"));
  EXPECT_NEAR(k / 15.0, 1.07, 0.07);  // the first tick past 1 s
  const TickReport after = navigator.step(blank_frame(k / 15.0, true));
  EXPECT_EQ(after.behavior, Behavior::failed);
  EXPECT_EQ(after.command.angular, 0.0);
}

TEST(Navigator, StopsWithinOneTickWhenTheLaserGoesQuiet) {
  NavigatorConfig config;
  Navigator navigator(config, scene::textured_target());
  double t = 0.0;
  const double period = 1.0 / 15.0;
  for (int k = 0; k < 10; ++k, t += period) {
    navigator.step(blank_frame(t, true));
  }
  const double last_scan = t - period;
  // No scan from now on: the first tick later than the laser timeout commands zero velocity.
  TickReport report;
  while (true) {
    report = navigator.step(blank_frame(t, false));
    if (t - last_scan > config.safety.laser_timeout) {
      break;
    }
    EXPECT_EQ(report.behavior, Behavior::search) << t;
    t += period;
  }
  EXPECT_EQ(report.behavior, Behavior::safe_stop);
  EXPECT_TRUE(report.laser_stale);
  EXPECT_EQ(report.command.linear, 0.0);
  EXPECT_EQ(report.command.angular, 0.0);
  // When scans come back the search resumes.
  t += period;
  EXPECT_EQ(navigator.step(blank_frame(t, true)).behavior, Behavior::search);
}

// A scan of a wall 2 m ahead across the whole field of view, each beam with 1 cm of noise from `rng`.
vsnav::laser::LaserScan noisy_wall_scan(double stamp, std::mt19937_64& rng) {
  vsnav::laser::LaserScan scan = empty_scan(stamp);
  std::normal_distribution<double> noise(0.0, 0.01);
  for (double& range : scan.ranges) {
    range = 2.0 + noise(rng);
  }
  return scan;
}

TEST(Navigator, AFrozenLaserWithFreshStampsIsASafeStopUntilTheScansChangeAgain) {
  NavigatorConfig config;
  Navigator navigator(config, scene::textured_target());
  std::mt19937_64 rng(4);
  const double period = 0.1;  // one frame per scan, at the laser's 10 Hz
  int k = 0;
  // The robot turns (the odometry says so) and the scans are noisy: a live laser.
  const auto frame_at = [&](int tick, const vsnav::laser::LaserScan& scan) {
    SensorFrame frame = blank_frame(tick * period, false);
    frame.odom->odom_T_robot = {0.0, 0.0, 0.03 * tick};
    frame.scan = scan;
    frame.scan->stamp = frame.stamp;
    return frame;
  };
  for (; k < 10; ++k) {
    const TickReport report = navigator.step(frame_at(k, noisy_wall_scan(0.0, rng)));
    EXPECT_FALSE(report.laser_stale) << k;
  }
  // The driver hangs: the last ranges again and again, under new stamps.
  const vsnav::laser::LaserScan last = noisy_wall_scan(0.0, rng);
  navigator.step(frame_at(k++, last));
  TickReport report;
  for (int repeat = 1; repeat < config.safety.frozen_scans; ++repeat, ++k) {
    report = navigator.step(frame_at(k, last));
    EXPECT_EQ(report.laser_frozen, repeat + 1 == config.safety.frozen_scans) << repeat;
  }
  // The frozen_scans-th identical scan: stopped, and the report says why.
  EXPECT_TRUE(report.laser_stale);
  EXPECT_EQ(report.behavior, Behavior::safe_stop);
  EXPECT_EQ(report.command.linear, 0.0);
  EXPECT_EQ(report.command.angular, 0.0);
  EXPECT_THAT(std::string(vsnav::navigation::laser_stop_reason(report)), ::testing::HasSubstr("laser frozen"));
  // It stays stopped for as long as the scans stay the same, fresh stamps or not.
  for (int repeat = 0; repeat < 10; ++repeat, ++k) {
    EXPECT_EQ(navigator.step(frame_at(k, last)).behavior, Behavior::safe_stop);
  }
  // A scan that differs is a live laser again: the search goes on.
  report = navigator.step(frame_at(k, noisy_wall_scan(0.0, rng)));
  EXPECT_FALSE(report.laser_frozen);
  EXPECT_FALSE(report.laser_stale);
  EXPECT_EQ(report.behavior, Behavior::search);
}

TEST(Navigator, NoScanAtAllIsASafeStopFromTheStart) {
  Navigator navigator(NavigatorConfig{}, scene::textured_target());
  navigator.step(blank_frame(0.0, false));
  const TickReport report = navigator.step(blank_frame(0.1, false));
  EXPECT_EQ(report.behavior, Behavior::safe_stop);
  EXPECT_EQ(report.command.angular, 0.0);
}

TEST(Navigator, FindsItsTargetInTheReferenceViewAndStopsThere) {
  Navigator navigator(NavigatorConfig{}, scene::textured_target());
  SensorFrame frame = blank_frame(0.0, true);
  frame.image = scene::textured_target().reference_image;
  TickReport report = navigator.step(frame);
  EXPECT_EQ(report.target, vsnav::navigation::TargetState::visible);
  ASSERT_TRUE(report.visible_corners.has_value());
  for (int k = 1; k < 5 && !navigator.finished(); ++k) {
    frame.stamp = k / 15.0;
    frame.scan = empty_scan(frame.stamp);
    report = navigator.step(frame);
  }
  // At the goal the pose error is zero: the goal task's stop criterion holds on the tracked target.
  EXPECT_EQ(report.behavior, Behavior::stop);
  EXPECT_EQ(navigator.state(), vsnav::navigation::MissionState::reached);
  EXPECT_LT(report.visual_error, 1e-3);
}

TEST(Navigator, RefusesStampsThatDoNotAdvanceAndImagesThatAreNotGrey) {
  Navigator navigator(NavigatorConfig{}, scene::textured_target());
  navigator.step(blank_frame(1.0, true));
  EXPECT_THROW(navigator.step(blank_frame(1.0, true)), vsnav::InputError);
  EXPECT_THROW(navigator.step(blank_frame(std::nan(""), true)), vsnav::InputError);
  SensorFrame colour = blank_frame(2.0, true);
  colour.image = cv::Mat(480, 640, CV_8UC3, cv::Scalar(1, 2, 3));
  EXPECT_THROW(navigator.step(colour), vsnav::InputError);
}

// A mission of `ticks` frames from `start` [s]: the reference view shrunk to 0.6 (the goal farther ahead: the goal
// task drives forward) and shifted a pixel more each tick, a blank image every fourth tick (the target lost and
// estimated), a box 0.6 m ahead in the scans from the fifth tick (avoidance), odometry creeping forward.
std::vector<SensorFrame> eventful_mission(double start, int ticks) {
  const cv::Mat& reference = scene::textured_target().reference_image;
  cv::Mat far_view;
  cv::resize(reference, far_view, cv::Size(), 0.6, 0.6, cv::INTER_AREA);
  std::vector<SensorFrame> frames;
  for (int k = 0; k < ticks; ++k) {
    const double stamp = start + k / 15.0;
    SensorFrame frame = blank_frame(stamp, true);
    frame.odom->odom_T_robot = {0.02 * k, 0.0, 0.0};
    frame.odom->linear = 0.3;
    if (k % 4 != 3) {
      cv::Mat view(reference.size(), CV_8UC1, cv::Scalar(128));
      far_view.copyTo(view(cv::Rect((reference.cols - far_view.cols) / 2 + k, (reference.rows - far_view.rows) / 2,
                                    far_view.cols, far_view.rows)));
      frame.image = view;
    }
    if (k >= 4) {
      const auto& scan = *frame.scan;
      auto& ranges = frame.scan->ranges;
      for (std::size_t beam = 0; beam < ranges.size(); ++beam) {
        const double angle = scan.angle_min + static_cast<double>(beam) * scan.angle_increment;
        if (std::abs(angle) < 0.3) {
          ranges[beam] = 0.6 / std::cos(angle);
        }
      }
    }
    frames.push_back(std::move(frame));
  }
  return frames;
}

void expect_same_reports(const TickReport& expected, const TickReport& actual, int tick) {
  SCOPED_TRACE("tick " + std::to_string(tick));
  EXPECT_EQ(actual.command.linear, expected.command.linear);
  EXPECT_EQ(actual.command.angular, expected.command.angular);
  EXPECT_EQ(actual.behavior, expected.behavior);
  EXPECT_EQ(actual.lambda, expected.lambda);
  EXPECT_EQ(actual.target, expected.target);
  EXPECT_EQ(actual.visual_error, expected.visual_error);
  EXPECT_EQ(actual.detector_ran, expected.detector_ran);
  EXPECT_EQ(actual.laser_stale, expected.laser_stale);
  EXPECT_EQ(actual.obstacle_boundaries.size(), expected.obstacle_boundaries.size());
  EXPECT_EQ(actual.goal_T_robot.has_value(), expected.goal_T_robot.has_value());
  if (actual.goal_T_robot && expected.goal_T_robot) {
    EXPECT_EQ(actual.goal_T_robot->x, expected.goal_T_robot->x);
    EXPECT_EQ(actual.goal_T_robot->theta, expected.goal_T_robot->theta);
  }
  EXPECT_EQ(actual.plane_distance, expected.plane_distance);
}

TEST(Navigator, ARestartedNavigatorReportsWhatANewOneReports) {
  const std::vector<SensorFrame> second = eventful_mission(0.0, 24);
  Navigator fresh(NavigatorConfig{}, scene::textured_target());
  std::vector<TickReport> expected;
  for (const SensorFrame& frame : second) {
    expected.push_back(fresh.step(frame));
  }
  // What the test is about happened: tracking, an estimated target, an avoidance.
  const auto saw = [&](auto predicate) { return std::any_of(expected.begin(), expected.end(), predicate); };
  EXPECT_TRUE(saw([](const TickReport& r) { return r.target == vsnav::navigation::TargetState::visible; }));
  EXPECT_TRUE(saw([](const TickReport& r) { return r.target == vsnav::navigation::TargetState::estimated; }));
  EXPECT_TRUE(saw([](const TickReport& r) { return r.behavior == Behavior::avoid; }));

  // The same navigator after a first mission that ended later than the second one starts (stamps from 0 again).
  Navigator restarted(NavigatorConfig{}, scene::textured_target());
  for (const SensorFrame& frame : eventful_mission(10.0, 30)) {
    restarted.step(frame);
  }
  restarted.restart();
  for (std::size_t k = 0; k < second.size(); ++k) {
    expect_same_reports(expected[k], restarted.step(second[k]), static_cast<int>(k));
  }
}

// A route of two key views, both of the scene's poster: the goal, then 0.5 m back from it.
vsnav::navigation::Route scene_route() {
  const vsnav::navigation::MissionTarget target = scene::textured_target();
  vsnav::navigation::KeyView key;
  key.reference_image = target.reference_image;
  key.reference_corners = target.reference_corners;
  key.landmark_size = target.poster_size;
  vsnav::navigation::Route route;
  key.previous_T_key = scene::kGoal;
  route.key_views.push_back(key);
  key.previous_T_key = {-0.5, 0.0, 0.0};
  route.key_views.push_back(key);
  return route;
}

TEST(Navigator, ARestartedRouteNavigatorReportsWhatANewOneReports) {
  const std::vector<SensorFrame> second = eventful_mission(0.0, 24);
  Navigator fresh(NavigatorConfig{}, scene::textured_target(), scene_route());
  std::vector<TickReport> expected;
  for (const SensorFrame& frame : second) {
    expected.push_back(fresh.step(frame));
  }
  EXPECT_TRUE(std::any_of(expected.begin(), expected.end(), [](const TickReport& r) {
    return r.target == vsnav::navigation::TargetState::visible;
  }));
  Navigator restarted(NavigatorConfig{}, scene::textured_target(), scene_route());
  for (const SensorFrame& frame : eventful_mission(10.0, 30)) {
    restarted.step(frame);
  }
  restarted.restart();
  for (std::size_t k = 0; k < second.size(); ++k) {
    const TickReport report = restarted.step(second[k]);
    expect_same_reports(expected[k], report, static_cast<int>(k));
    EXPECT_EQ(report.leg, expected[k].leg) << k;
  }
}

// Frames from the first key view of scene_route: its reference image itself, the robot at rest.
std::vector<SensorFrame> at_the_first_key_view(double start, int ticks) {
  std::vector<SensorFrame> frames;
  for (int k = 0; k < ticks; ++k) {
    SensorFrame frame = blank_frame(start + k / 15.0, true);
    frame.image = scene::textured_target().reference_image.clone();
    frames.push_back(frame);
  }
  return frames;
}

TEST(Navigator, ARouteNavigatorRestartedAfterASwitchReportsWhatANewOneReports) {
  const std::vector<SensorFrame> frames = at_the_first_key_view(0.0, 12);
  Navigator fresh(NavigatorConfig{}, scene::textured_target(), scene_route());
  std::vector<TickReport> expected;
  for (const SensorFrame& frame : frames) {
    expected.push_back(fresh.step(frame));
  }
  ASSERT_TRUE(std::any_of(expected.begin(), expected.end(), [](const TickReport& r) { return r.leg == 1; }));
  Navigator restarted(NavigatorConfig{}, scene::textured_target(), scene_route());
  bool switched = false;  // the restart comes after the switch to the second leg
  for (const SensorFrame& frame : at_the_first_key_view(10.0, 12)) {
    switched = switched || restarted.step(frame).leg == 1;
  }
  ASSERT_TRUE(switched);
  restarted.restart();
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const TickReport report = restarted.step(frames[k]);
    expect_same_reports(expected[k], report, static_cast<int>(k));
    EXPECT_EQ(report.leg, expected[k].leg) << k;
  }
}

TEST(Navigator, ARouteThatFailsSaysOnWhichLeg) {
  NavigatorConfig config;
  config.behavior.search_timeout = 0.5;
  vsnav::navigation::Route route = scene_route();
  route.key_views[0].landmark = "sign";
  Navigator navigator(config, scene::textured_target(), route);
  for (int k = 0; k < 20 && !navigator.finished(); ++k) {
    navigator.step(blank_frame(k / 15.0, true));
  }
  ASSERT_EQ(navigator.state(), vsnav::navigation::MissionState::failed);
  EXPECT_EQ(navigator.failure_reason(), "leg 1 of 2 (to the key view of 'sign'): " +
                                            navigator.behavior_machine().failure_reason());
  EXPECT_THAT(navigator.failure_reason(), testing::HasSubstr("behavior.search_timeout"));
}

TEST(Navigator, RefusesAnInvalidRoute) {
  vsnav::navigation::Route route = scene_route();
  route.key_views[1].reference_corners[2].x() = 5000.0;
  try {
    Navigator navigator(NavigatorConfig{}, scene::textured_target(), route);
    FAIL() << "no error";
  } catch (const vsnav::InputError& e) {
    EXPECT_THAT(e.what(), testing::StartsWith("key_views[1].corners: "));
  }
}

TEST(Navigator, RunsAgainAfterRestartingAMissionThatFailed) {
  NavigatorConfig config;
  config.behavior.search_timeout = 0.5;
  Navigator navigator(config, scene::textured_target());
  for (int k = 0; k < 20 && !navigator.finished(); ++k) {
    navigator.step(blank_frame(k / 15.0, true));
  }
  ASSERT_EQ(navigator.state(), vsnav::navigation::MissionState::failed);
  navigator.restart();
  EXPECT_EQ(navigator.state(), vsnav::navigation::MissionState::running);
  EXPECT_EQ(navigator.step(blank_frame(0.0, true)).behavior, Behavior::recognize);
}

TEST(Navigator, RefusesAnInvalidConfiguration) {
  NavigatorConfig config;
  config.avoidance.envelopes.d0 = 0.1;  // inside the footprint
  EXPECT_THROW(Navigator(config, scene::textured_target()), vsnav::ConfigError);
}

}  // namespace
