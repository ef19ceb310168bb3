#include "vsnav_ros/message_conversions.hpp"

#include <gmock/gmock.h>
#include <opencv2/core.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "vsnav/error.hpp"
#include "vsnav_ros/status_json.hpp"
#include "vsnav_ros/tick_drawing.hpp"

namespace vsnav::ros_adapter {
namespace {

sensor_msgs::Image colour_image(const std::string& encoding, std::uint8_t c0, std::uint8_t c1, std::uint8_t c2) {
  sensor_msgs::Image image;
  image.width = 4;
  image.height = 3;
  image.encoding = encoding;
  image.step = 4 * 3 + 2;  // rows padded by 2 bytes, as some drivers do
  image.data.assign(image.step * image.height, 0);
  for (std::uint32_t row = 0; row < image.height; ++row) {
    for (std::uint32_t col = 0; col < image.width; ++col) {
      image.data[row * image.step + col * 3 + 0] = c0;
      image.data[row * image.step + col * 3 + 1] = c1;
      image.data[row * image.step + col * 3 + 2] = c2;
    }
  }
  return image;
}

TEST(GreyImage, WeighsBgrAndRgbChannelsByTheirColour) {
  // Pure red: 0.299 · 255 ≈ 76 grey levels, whichever order the channels come in.
  const cv::Mat from_bgr = grey_image(colour_image("bgr8", 0, 0, 255));
  const cv::Mat from_rgb = grey_image(colour_image("rgb8", 255, 0, 0));
  ASSERT_EQ(from_bgr.type(), CV_8UC1);
  EXPECT_EQ(from_bgr.cols, 4);
  EXPECT_EQ(from_bgr.rows, 3);
  EXPECT_NEAR(from_bgr.at<std::uint8_t>(2, 3), 76, 1);
  EXPECT_NEAR(from_rgb.at<std::uint8_t>(2, 3), 76, 1);
}

TEST(GreyImage, CopiesMono8AndRoundTripsThroughToImageMessage) {
  cv::Mat grey(5, 7, CV_8UC1);
  cv::randu(grey, 0, 256);
  const sensor_msgs::Image message = to_image_message(grey, "camera_optical", 12.5);
  EXPECT_EQ(message.encoding, "mono8");
  EXPECT_DOUBLE_EQ(message.header.stamp.toSec(), 12.5);
  const cv::Mat back = grey_image(message);
  EXPECT_EQ(cv::norm(back, grey, cv::NORM_INF), 0.0);
}

TEST(GreyImage, RejectsAnUnsupportedEncodingNamingIt) {
  sensor_msgs::Image image = colour_image("bgr8", 1, 2, 3);
  image.encoding = "16UC1";
  EXPECT_THAT([&] { grey_image(image); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("encoding '16UC1' is not supported")));
}

TEST(GreyImage, RejectsDataShorterThanItsSize) {
  sensor_msgs::Image image = colour_image("bgr8", 1, 2, 3);
  image.data.resize(10);
  EXPECT_THROW(grey_image(image), InputError);
}

TEST(ScanConversion, ReadsAClockwiseSweepBackwards) {
  sensor_msgs::LaserScan message;
  message.header.stamp = ::ros::Time(3.0);
  message.angle_min = 1.0F;
  message.angle_increment = -0.5F;
  message.range_min = 0.1F;
  message.range_max = 10.0F;
  message.ranges = {1.0F, 2.0F, 3.0F};  // at +1, +0.5, 0 rad
  const laser::LaserScan scan = from_message(message);
  EXPECT_DOUBLE_EQ(scan.stamp, 3.0);
  EXPECT_NEAR(scan.angle_min, 0.0, 1e-7);
  EXPECT_NEAR(scan.angle_increment, 0.5, 1e-7);
  ASSERT_EQ(scan.ranges.size(), 3U);
  EXPECT_EQ(scan.ranges[0], 3.0);  // the beam at 0 rad
  EXPECT_EQ(scan.ranges[2], 1.0);  // the beam at +1 rad
}

TEST(ScanConversion, RejectsAScanWithoutBeams) {
  sensor_msgs::LaserScan message;
  message.angle_increment = 0.01F;
  message.range_max = 10.0F;
  EXPECT_THROW(from_message(message), InputError);
}

TEST(CameraInfoConversion, PrefersTheRectifiedProjectionOverK) {
  sensor_msgs::CameraInfo info;
  info.width = 640;
  info.height = 480;
  info.K = {500.0, 0.0, 321.0, 0.0, 501.0, 241.0, 0.0, 0.0, 1.0};
  info.P = {480.0, 0.0, 318.0, 0.0, 0.0, 482.0, 238.0, 0.0, 0.0, 0.0, 1.0, 0.0};
  const geometry::PinholeCamera camera = camera_from_info(info);
  EXPECT_EQ(camera.intrinsics().fu, 480.0);
  EXPECT_EQ(camera.intrinsics().fv, 482.0);
  EXPECT_EQ(camera.intrinsics().uc, 318.0);
  EXPECT_EQ(camera.intrinsics().vc, 238.0);
  info.P = {};
  EXPECT_EQ(camera_from_info(info).intrinsics().fu, 500.0);
}

TEST(CameraInfoConversion, RoundTripsAPinholeCamera) {
  const geometry::PinholeCamera camera({554.0, 555.0, 320.5, 239.5, 0.0}, 640, 480);
  const geometry::PinholeCamera back = camera_from_info(to_camera_info(camera, "camera_optical", 1.0));
  EXPECT_EQ(back.intrinsics().fu, 554.0);
  EXPECT_EQ(back.intrinsics().vc, 239.5);
  EXPECT_EQ(back.width(), 640);
}

TEST(CameraInfoConversion, RejectsAnUncalibratedCamera) {
  sensor_msgs::CameraInfo info;
  info.width = 640;
  info.height = 480;
  EXPECT_THAT([&] { camera_from_info(info); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("calibrate")));
}

TEST(OdometryConversion, RoundTripsPoseAndTwistOverHeadings) {
  for (const double theta : {-3.0, -1.0, 0.0, 0.5, 2.9}) {
    navigation::OdometryReading reading;
    reading.stamp = 4.25;
    reading.odom_T_robot = {1.5, -2.0, theta};
    reading.linear = 0.3;
    reading.angular = -0.2;
    const nav_msgs::Odometry message = to_odometry_message(reading, "odom", "base_link");
    EXPECT_EQ(message.header.frame_id, "odom");
    EXPECT_EQ(message.child_frame_id, "base_link");
    const navigation::OdometryReading back = from_message(message);
    EXPECT_NEAR(back.stamp, 4.25, 1e-9);
    EXPECT_NEAR(back.odom_T_robot.x, 1.5, 1e-12);
    EXPECT_NEAR(std::remainder(back.odom_T_robot.theta - theta, 2.0 * M_PI), 0.0, 1e-12) << theta;
    EXPECT_EQ(back.linear, 0.3);
    EXPECT_EQ(back.angular, -0.2);
  }
}

TEST(TransformConversion, NormalisesTheQuaternionAndKeepsTheTranslation) {
  geometry_msgs::TransformStamped t;
  t.header.frame_id = "base_link";
  t.child_frame_id = "laser";
  t.transform.translation.x = 0.2;
  t.transform.translation.z = 0.3;
  // A yaw of 0.5 rad, the quaternion scaled by 3 (a hand-written URDF's): tf2 normalises it.
  t.transform.rotation.z = 3.0 * std::sin(0.25);
  t.transform.rotation.w = 3.0 * std::cos(0.25);
  const Eigen::Isometry3d base_T_laser = transform_of(t);
  EXPECT_NEAR((base_T_laser.translation() - Eigen::Vector3d(0.2, 0.0, 0.3)).norm(), 0.0, 1e-15);
  const Eigen::Matrix3d expected = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LT((base_T_laser.linear() - expected).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(TransformConversion, RejectsNonFiniteValuesAndAQuaternionWithoutLengthNamingTheFrames) {
  geometry_msgs::TransformStamped t;
  t.header.frame_id = "base_link";
  t.child_frame_id = "camera_link";
  t.transform.rotation.w = 0.0;  // all four zero: no rotation at all, not the identity
  EXPECT_THAT([&] { transform_of(t); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("base_link → camera_link")));
  t.transform.rotation.w = 1.0;
  t.transform.translation.y = std::nan("");
  EXPECT_THROW(transform_of(t), InputError);
  t.transform.translation.y = 0.0;
  t.transform.rotation.x = std::numeric_limits<double>::infinity();
  EXPECT_THROW(transform_of(t), InputError);
}

TEST(TwistConversion, PutsUpsilonOnXAndOmegaOnZ) {
  const geometry_msgs::Twist twist = to_twist({0.25, -0.5});
  EXPECT_EQ(twist.linear.x, 0.25);
  EXPECT_EQ(twist.angular.z, -0.5);
  EXPECT_EQ(twist.linear.y, 0.0);
}

TEST(TickDrawing, OffsetsTheEnvelopesFromTheBoundary) {
  navigation::TickReport tick;
  tick.obstacle_boundaries = {{{2.0, -1.0}, {2.0, 0.0}, {2.0, 1.0}}};  // the wall x = 2 m, the robot at the origin
  const TickDrawing drawing = tick_drawing(tick, DrawingSettings{0.6, 1.1, 4.0, 0.1});
  ASSERT_EQ(drawing.inner_envelopes.size(), 1U);
  // The offset curves lie on the sensor's side, d₀ and d₊ before the wall: their points nearest the robot.
  double inner_min = 1e9;
  for (const Eigen::Vector2d& p : drawing.inner_envelopes[0]) {
    inner_min = std::min(inner_min, p.norm());
  }
  double outer_min = 1e9;
  for (const Eigen::Vector2d& p : drawing.outer_envelopes[0]) {
    outer_min = std::min(outer_min, p.norm());
  }
  EXPECT_NEAR(inner_min, 2.0 - 0.6, 1e-6);
  EXPECT_NEAR(outer_min, 2.0 - 1.1, 1e-6);
  // The predicted path of a robot at rest stays where it is.
  ASSERT_FALSE(drawing.predicted_path.empty());
  EXPECT_NEAR(drawing.predicted_path.back().norm(), 0.0, 1e-12);
}

TEST(TickStatus, IsJsonWithTheBehaviourLambdaAndTarget) {
  navigation::TickReport tick;
  tick.stamp = 2.0;
  tick.behavior = navigation::Behavior::avoid;
  tick.lambda = 0.4;
  tick.target = navigation::TargetState::estimated;
  const nlohmann::json status = nlohmann::json::parse(tick_status_json(tick, "running", ""));
  EXPECT_EQ(status.at("behavior"), "avoid");
  EXPECT_EQ(status.at("lambda"), 0.4);
  EXPECT_EQ(status.at("target"), "estimated");
  EXPECT_EQ(status.at("state"), "running");
  EXPECT_EQ(status.at("leg"), 0);
  tick.leg = 2;
  EXPECT_EQ(nlohmann::json::parse(tick_status_json(tick, "running", "")).at("leg"), 2);
}

TEST(TickMarkers, ARoutesKeyViewsAreArrowsWhereTheRobotSeesThemTheCurrentOneBrighter) {
  navigation::TickReport tick;
  tick.odom_T_robot = {1.0, 0.0, M_PI / 2.0};
  tick.leg = 1;
  TickDrawing drawing = tick_drawing(tick, DrawingSettings{});
  draw_key_views(drawing, {{1.0, 2.0, M_PI / 2.0}, {3.0, 0.0, 0.0}}, tick);
  ASSERT_EQ(drawing.key_views.size(), 2u);
  EXPECT_NEAR(drawing.key_views[0].x, 2.0, 1e-12);  // 2 m ahead of a robot facing +y
  EXPECT_NEAR(drawing.key_views[0].y, 0.0, 1e-12);
  EXPECT_NEAR(drawing.key_views[1].y, -2.0, 1e-12);  // to its right
  const visualization_msgs::MarkerArray markers = tick_markers(tick, drawing, {"base_link", 5.0});
  std::vector<const visualization_msgs::Marker*> keys;
  for (const visualization_msgs::Marker& m : markers.markers) {
    if (m.ns == "key_views") {
      keys.push_back(&m);
    }
  }
  ASSERT_EQ(keys.size(), 2u);
  EXPECT_EQ(keys[0]->type, visualization_msgs::Marker::ARROW);
  EXPECT_NEAR(keys[0]->pose.position.x, 2.0, 1e-12);
  EXPECT_GT(keys[1]->color.r, keys[0]->color.r);  // the leg's key view
}

TEST(TickMarkers, TrackedObstaclesAreDiscsWithTheirIdsAndTheMovingOnesVelocity) {
  navigation::TickReport tick;
  tick.tracks = {{7, {2.0, 1.0}, {0.0, -1.2}, true, 0.25}, {9, {1.0, -1.0}, {0.0, 0.0}, false, 0.3}};
  const visualization_msgs::MarkerArray markers = tick_markers(tick, tick_drawing(tick, DrawingSettings{}), {});
  std::map<std::string, std::vector<const visualization_msgs::Marker*>> by_ns;
  for (const visualization_msgs::Marker& m : markers.markers) {
    by_ns[m.ns].push_back(&m);
  }
  ASSERT_EQ(by_ns["tracks"].size(), 2u);
  EXPECT_EQ(by_ns["tracks"][0]->id, 7);
  EXPECT_EQ(by_ns["tracks"][0]->type, visualization_msgs::Marker::CYLINDER);
  EXPECT_NEAR(by_ns["tracks"][0]->pose.position.x, 2.0, 1e-12);
  EXPECT_NEAR(by_ns["tracks"][0]->scale.x, 0.5, 1e-12);  // its diameter
  EXPECT_GT(by_ns["tracks"][0]->color.r, by_ns["tracks"][1]->color.r);  // moving: magenta, static: grey
  ASSERT_EQ(by_ns["track_ids"].size(), 2u);
  EXPECT_EQ(by_ns["track_ids"][1]->text, "#9");
  ASSERT_EQ(by_ns["track_velocities"].size(), 1u);  // the moving one only
  const visualization_msgs::Marker& velocity = *by_ns["track_velocities"][0];
  EXPECT_NEAR(velocity.scale.x, 1.2, 1e-12);  // 1 s of it
  EXPECT_NEAR(2.0 * std::atan2(velocity.pose.orientation.z, velocity.pose.orientation.w), -M_PI / 2.0, 1e-9);
}

TEST(TickMarkers, ClearOldMarkersAndDrawBoundaryEnvelopesPathAndTarget) {
  navigation::TickReport tick;
  tick.command = {0.2, 0.0};
  tick.obstacle_boundaries = {{{1.0, -0.5}, {1.0, 0.0}, {1.0, 0.5}}};
  tick.target = navigation::TargetState::estimated;
  tick.goal_T_robot = geometry::Pose2{-3.0, 0.0, 0.0};
  const TickDrawing drawing = tick_drawing(tick, DrawingSettings{});
  const visualization_msgs::MarkerArray markers = tick_markers(tick, drawing, {"base_link", 5.0});
  ASSERT_FALSE(markers.markers.empty());
  EXPECT_EQ(markers.markers.front().action, visualization_msgs::Marker::DELETEALL);
  std::map<std::string, const visualization_msgs::Marker*> by_ns;
  for (const visualization_msgs::Marker& m : markers.markers) {
    by_ns[m.ns] = &m;
    if (m.action == visualization_msgs::Marker::ADD) {
      EXPECT_EQ(m.header.frame_id, "base_link");
    }
  }
  ASSERT_TRUE(by_ns.count("boundaries") && by_ns.count("envelope_d0") && by_ns.count("envelope_d_plus") &&
              by_ns.count("predicted_path") && by_ns.count("target"));
  // The boundary is the straight line x = 1 (collinear de Boor points).
  for (const geometry_msgs::Point& p : by_ns["boundaries"]->points) {
    EXPECT_NEAR(p.x, 1.0, 1e-9);
  }
  // Straight ahead at 0.2 m/s for the 4 s horizon: 0.8 m.
  EXPECT_NEAR(by_ns["predicted_path"]->points.back().x, 0.8, 0.1 * 0.2 + 1e-9);
  // The goal 3 m ahead of the robot (robot 3 m behind the goal), orange: virtual.
  EXPECT_NEAR(by_ns["target"]->pose.position.x, 3.0, 1e-12);
  EXPECT_GT(by_ns["target"]->color.r, 0.9F);
}

}  // namespace
}  // namespace vsnav::ros_adapter
