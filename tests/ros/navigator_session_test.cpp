#include "vsnav_ros/navigator_session.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "vsnav/error.hpp"

namespace vsnav::ros_adapter {
namespace {

// A 640 × 480 reference: a poster of random blocks on a plain wall, written for each test to a file of its own
// (ctest runs the tests as processes side by side, and one would read the file while another rewrites it).
std::string reference_file() {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("vsnav_session_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".png");
  cv::Mat image(480, 640, CV_8UC1, cv::Scalar(128));
  cv::RNG rng(3);
  for (int y = 120; y < 360; y += 16) {
    for (int x = 160; x < 480; x += 16) {
      image(cv::Rect(x, y, 16, 16)).setTo(cv::Scalar(rng.uniform(0, 256)));
    }
  }
  cv::imwrite(path.string(), image);
  return path.string();
}

NodeParameters parameters() {
  NodeParameters p;
  p.reference_image = reference_file();
  p.reference_corners = {160, 120, 480, 120, 480, 360, 160, 360};
  return p;
}

const geometry::PinholeCamera kCamera({554.3, 554.3, 320.0, 240.0, 0.0}, 640, 480);
const cv::Mat kWall(480, 640, CV_8UC1, cv::Scalar(100));

laser::LaserScan free_scan(double stamp) {
  laser::LaserScan scan;
  scan.stamp = stamp;
  scan.angle_min = -2.0;
  scan.angle_increment = 4.0 / 359.0;
  scan.range_min = 0.02;
  scan.range_max = 30.0;
  scan.ranges.assign(360, 5.0);
  return scan;
}

navigation::OdometryReading at_rest(double stamp) {
  navigation::OdometryReading reading;
  reading.stamp = stamp;
  return reading;
}

// Feeds fresh data at 15 Hz from `t0` for `frames` frames; the last output.
std::optional<SessionOutput> drive(NavigatorSession& session, double t0, int frames, bool odometry = true) {
  std::optional<SessionOutput> last;
  for (int i = 0; i < frames; ++i) {
    const double t = t0 + i / 15.0;
    session.on_scan(free_scan(t));
    if (odometry) {
      session.on_odometry(at_rest(t));
    }
    last = session.on_image(kWall, t, t);
  }
  return last;
}

std::string note(const SessionOutput& output) { return nlohmann::json::parse(output.status).at("note"); }

TEST(NavigatorSession, WaitsForCameraInfoStandingStill) {
  NavigatorSession session(parameters());
  const auto output = drive(session, 10.0, 3);
  ASSERT_TRUE(output);
  EXPECT_EQ(output->command.angular, 0.0);
  EXPECT_EQ(note(*output), "no camera_info received yet");
}

TEST(NavigatorSession, SearchesForAPosterNeverSeenAndStopsOnStaleOdometry) {
  NavigatorSession session(parameters());
  session.on_camera(kCamera);
  const auto fresh = drive(session, 10.0, 10);
  ASSERT_TRUE(fresh && fresh->tick);
  EXPECT_EQ(fresh->tick->behavior, navigation::Behavior::search);
  EXPECT_NEAR(fresh->command.angular, 0.3, 1e-9);  // search.turn_rate

  const auto stale = drive(session, 11.0, 10, false);  // odometry stopped at 10.6 s
  ASSERT_TRUE(stale);
  EXPECT_EQ(stale->command.angular, 0.0);
  EXPECT_EQ(stale->command.linear, 0.0);
  EXPECT_THAT(note(*stale), ::testing::HasSubstr("odometry"));
}

TEST(NavigatorSession, SaysTheLaserIsFrozenWhenItsScansRepeatWhileTheRobotMoves) {
  NavigatorSession session(parameters());
  session.on_camera(kCamera);
  std::optional<SessionOutput> last;
  for (int i = 0; i < 10; ++i) {
    const double t = 10.0 + i / 15.0;
    session.on_scan(free_scan(t));  // the same ranges every time, fresh stamps: a hung driver behind its node
    navigation::OdometryReading moving = at_rest(t);
    moving.odom_T_robot = {0.0, 0.0, 0.02 * i};  // turning on the spot (the search)
    session.on_odometry(moving);
    last = session.on_image(kWall, t, t);
  }
  ASSERT_TRUE(last && last->tick);
  EXPECT_TRUE(last->tick->laser_frozen);
  EXPECT_EQ(last->tick->behavior, navigation::Behavior::safe_stop);
  EXPECT_EQ(last->command.angular, 0.0);
  EXPECT_THAT(note(*last), ::testing::HasSubstr("laser frozen"));
  EXPECT_TRUE(nlohmann::json::parse(last->status).at("laser_frozen").get<bool>());
}

TEST(NavigatorSession, WatchdogStopsTheRobotWhenImagesStop) {
  NavigatorSession session(parameters());
  session.on_camera(kCamera);
  drive(session, 10.0, 10);
  const double last_image = 10.0 + 9 / 15.0;
  EXPECT_FALSE(session.on_watchdog(last_image + 0.3));  // within image_timeout (0.5 s)
  const auto stopped = session.on_watchdog(last_image + 0.7);
  ASSERT_TRUE(stopped);
  EXPECT_EQ(stopped->command.angular, 0.0);
  EXPECT_THAT(note(*stopped), ::testing::HasSubstr("camera image"));
}

TEST(NavigatorSession, CancelHoldsTheRobotUntilStartAndResetBeginsAnew) {
  NavigatorSession session(parameters());
  session.on_camera(kCamera);
  drive(session, 10.0, 5);
  EXPECT_TRUE(session.cancel().success);
  EXPECT_EQ(session.state(), "idle");
  EXPECT_FALSE(drive(session, 11.0, 3));  // nothing to publish: the robot was stopped by cancel
  EXPECT_FALSE(session.on_watchdog(20.0));
  EXPECT_TRUE(session.start().success);
  const auto resumed = drive(session, 12.0, 3);
  ASSERT_TRUE(resumed && resumed->tick);

  EXPECT_TRUE(session.reset().success);
  // A new mission may start earlier in time (a bag played again).
  const auto again = drive(session, 1.0, 3);
  ASSERT_TRUE(again && again->tick);
}

TEST(NavigatorSession, RefusesImagesThatGoBackInTime) {
  NavigatorSession session(parameters());
  session.on_camera(kCamera);
  drive(session, 10.0, 5);
  const auto output = session.on_image(kWall, 9.0, 11.0);
  ASSERT_TRUE(output);
  EXPECT_FALSE(output->tick);
  EXPECT_THAT(note(*output), ::testing::HasSubstr("~reset"));
}

TEST(NavigatorSession, NamesTheMissingReferenceParameters) {
  NodeParameters p = parameters();
  p.reference_corners.pop_back();
  EXPECT_THAT([&] { NavigatorSession session(p); },
              ::testing::ThrowsMessage<ConfigError>(::testing::HasSubstr("~reference_corners")));
  p = parameters();
  p.reference_image.clear();
  EXPECT_THAT([&] { NavigatorSession session(p); },
              ::testing::ThrowsMessage<ConfigError>(::testing::HasSubstr("~reference_image")));
  p = parameters();
  p.assignments = {"avoidance.d0=-1"};
  EXPECT_THAT([&] { NavigatorSession session(p); },
              ::testing::ThrowsMessage<ConfigError>(::testing::HasSubstr("avoidance.d0")));
  p = parameters();
  p.odom_timeout = 0.0;
  EXPECT_THAT([&] { NavigatorSession session(p); },
              ::testing::ThrowsMessage<ConfigError>(::testing::HasSubstr("~odom_timeout")));
}

// A route folder of two key views, both of the test reference, the second 2 m ahead of the first, written by hand
// in the format of docs/navigation.md, one per test.
std::string route_folder() {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() /
      ("vsnav_session_test_route_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  std::filesystem::create_directories(folder);
  std::filesystem::copy_file(reference_file(), folder / "key_00.png", std::filesystem::copy_options::overwrite_existing);
  std::filesystem::copy_file(reference_file(), folder / "key_01.png", std::filesystem::copy_options::overwrite_existing);
  std::ofstream(folder / "route.yaml")
      << "version: 1\nkey_views:\n"
         "  - {landmark: a, image: key_00.png, corners: [[160, 120], [480, 120], [480, 360], [160, 360]],\n"
         "     landmark_size: [0.6, 0.45], from_previous: {x: 1.0, y: 0.0, heading_deg: 0}}\n"
         "  - {landmark: b, image: key_01.png, corners: [[160, 120], [480, 120], [480, 360], [160, 360]],\n"
         "     landmark_size: [0.6, 0.45], from_previous: {x: 2.0, y: 0.0, heading_deg: 90}}\n";
  return folder.string();
}

TEST(NavigatorSession, ARouteFolderIsRepeatedWithItsLegInTheStatusAndItsKeyViewsToDraw) {
  NodeParameters p = parameters();
  p.reference_image.clear();
  p.reference_corners.clear();
  p.route = route_folder();
  NavigatorSession session(p);
  session.on_camera(kCamera);
  const auto output = drive(session, 10.0, 5);
  ASSERT_TRUE(output && output->tick);
  EXPECT_EQ(nlohmann::json::parse(output->status).at("leg"), 0);
  // At rest where the mission began: the key views where the route taught them from there.
  ASSERT_EQ(output->drawing.key_views.size(), 2u);
  EXPECT_NEAR(output->drawing.key_views[0].x, 1.0, 1e-9);
  EXPECT_NEAR(output->drawing.key_views[1].x, 3.0, 1e-9);
  EXPECT_NEAR(output->drawing.key_views[1].theta, M_PI / 2.0, 1e-9);
  EXPECT_EQ(output->drawing.leg, 0u);
}

TEST(NavigatorSession, ARouteAndAReferenceTogetherOrABadRouteFolderAreRefusedByName) {
  NodeParameters p = parameters();
  p.route = route_folder();
  EXPECT_THAT([&] { NavigatorSession session(p); },
              ::testing::ThrowsMessage<ConfigError>(::testing::HasSubstr("~route")));
  p = parameters();
  p.reference_image.clear();
  p.reference_corners.clear();
  p.route = (std::filesystem::temp_directory_path() / "vsnav_session_test_no_route").string();
  EXPECT_THAT([&] { NavigatorSession session(p); },
              ::testing::ThrowsMessage<ConfigError>(::testing::HasSubstr("route.yaml")));
}

}  // namespace
}  // namespace vsnav::ros_adapter
