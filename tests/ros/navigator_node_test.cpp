// The vsnav_ros node against a private rosmaster on loopback (tests/ros/ros_test_environment.hpp): this test
// publishes what a robot's drivers publish and reads cmd_vel and the status as a base controller would.

#include <gmock/gmock.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/String.h>
#include <std_srvs/Trigger.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <mutex>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "ros/ros_test_environment.hpp"

namespace {

using namespace std::chrono_literals;
using vsnav::testutil::ChildProcess;
using vsnav::testutil::PrivateRosMaster;

constexpr int kWidth = 640;
constexpr int kHeight = 480;
constexpr double kFrameRate = 15.0;  // [Hz] the thesis camera's

// A reference view: a poster of random blocks (plenty of corners for the detector) on a plain wall.
std::filesystem::path write_reference(const std::filesystem::path& dir) {
  cv::Mat image(kHeight, kWidth, CV_8UC1, cv::Scalar(128));
  cv::RNG rng(7);
  cv::Mat poster(240, 320, CV_8UC1);
  for (int y = 0; y < poster.rows; y += 16) {
    for (int x = 0; x < poster.cols; x += 16) {
      poster(cv::Rect(x, y, 16, 16)).setTo(cv::Scalar(rng.uniform(0, 256)));
    }
  }
  poster.copyTo(image(cv::Rect(160, 120, 320, 240)));
  const std::filesystem::path path = dir / "reference.png";
  cv::imwrite(path.string(), image);
  return path;
}

class NavigatorNodeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(master_.started()) << "rosmaster did not start";
    int argc = 0;
    ros::init(argc, nullptr, "vsnav_node_test", ros::init_options::AnonymousName | ros::init_options::NoSigintHandler);
    const auto end = std::chrono::steady_clock::now() + 20s;
    while (!ros::master::check() && std::chrono::steady_clock::now() < end) {
      std::this_thread::sleep_for(100ms);
    }
    ASSERT_TRUE(ros::master::check()) << "no master at " << master_.uri();
    node_.emplace();
    image_pub_ = node_->advertise<sensor_msgs::Image>("/camera/image_raw", 1);
    info_pub_ = node_->advertise<sensor_msgs::CameraInfo>("/camera/camera_info", 1);
    scan_pub_ = node_->advertise<sensor_msgs::LaserScan>("/scan", 1);
    odom_pub_ = node_->advertise<nav_msgs::Odometry>("/odom", 5);
    cmd_sub_ = node_->subscribe<geometry_msgs::Twist>("/cmd_vel", 100, [this](const geometry_msgs::Twist::ConstPtr& m) {
      const std::lock_guard lock(mutex_);
      twists_.push_back(*m);
    });
    status_sub_ = node_->subscribe<std_msgs::String>("/vsnav/status", 100, [this](const std_msgs::String::ConstPtr& m) {
      const std::lock_guard lock(mutex_);
      statuses_.push_back(nlohmann::json::parse(m->data));
    });
    spinner_.emplace(1);
    spinner_->start();
    reference_ = write_reference(master_.home());
  }

  void TearDown() override {
    node_process_.reset();  // before the master goes
    if (spinner_) {
      spinner_->stop();
    }
    node_.reset();
    ros::shutdown();
  }

  void start_node(const std::vector<std::string>& extra = {}) {
    std::vector<std::string> argv{VSNAV_ROS_NODE_EXECUTABLE, "__name:=vsnav", "_reference_image:=" + reference_.string(),
                                  "_reference_corners:=160,120,480,120,480,360,160,360"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    node_process_.emplace(argv);
    ASSERT_TRUE(node_process_->started());
    wait_for_node();
  }

  // Until the node has subscribed to the sensors and advertised its outputs (20 s at most).
  void wait_for_node() {
    const auto end = std::chrono::steady_clock::now() + 20s;
    while ((image_pub_.getNumSubscribers() == 0 || scan_pub_.getNumSubscribers() == 0 ||
            cmd_sub_.getNumPublishers() == 0 || status_sub_.getNumPublishers() == 0) &&
           std::chrono::steady_clock::now() < end) {
      std::this_thread::sleep_for(50ms);
    }
    ASSERT_GT(image_pub_.getNumSubscribers(), 0U) << "the node did not subscribe to the camera";
    ASSERT_GT(cmd_sub_.getNumPublishers(), 0U) << "the node does not publish cmd_vel";
  }

  // Publishes `seconds` of sensor data at the camera's rate: a plain wall (no poster in view), a 5 m free scan and
  // odometry of a robot at rest, each only when its flag is set.
  void publish(double seconds, bool images, bool scans, bool odometry) {
    const cv::Mat wall(kHeight, kWidth, CV_8UC3, cv::Scalar(90, 100, 110));
    for (int frame = 0; frame < static_cast<int>(seconds * kFrameRate); ++frame) {
      const ros::Time now = ros::Time::now();
      if (odometry) {
        nav_msgs::Odometry odom;
        odom.header.stamp = now;
        odom.header.frame_id = "odom";
        odom.child_frame_id = "base_link";
        odom.pose.pose.orientation.w = 1.0;
        odom_pub_.publish(odom);
      }
      if (scans) {
        sensor_msgs::LaserScan scan;
        scan.header.stamp = now;
        scan.header.frame_id = "laser";
        scan.angle_min = -2.0F;
        scan.angle_increment = 4.0F / 359.0F;
        scan.angle_max = 2.0F;
        scan.range_min = 0.02F;
        scan.range_max = 30.0F;
        scan.ranges.assign(360, 5.0F);
        scan_pub_.publish(scan);
      }
      if (images) {
        sensor_msgs::CameraInfo info;
        info.header.stamp = now;
        info.header.frame_id = "camera_optical";
        info.width = kWidth;
        info.height = kHeight;
        info.K = {554.3, 0.0, 320.0, 0.0, 554.3, 240.0, 0.0, 0.0, 1.0};
        info_pub_.publish(info);
        sensor_msgs::Image image;
        image.header = info.header;
        image.width = kWidth;
        image.height = kHeight;
        image.encoding = "bgr8";
        image.step = kWidth * 3;
        image.data.assign(wall.data, wall.data + wall.total() * 3);
        image_pub_.publish(image);
      }
      std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / kFrameRate));
    }
  }

  std::vector<geometry_msgs::Twist> twists() {
    const std::lock_guard lock(mutex_);
    return twists_;
  }
  std::vector<nlohmann::json> statuses() {
    const std::lock_guard lock(mutex_);
    return statuses_;
  }
  void forget_messages() {
    const std::lock_guard lock(mutex_);
    twists_.clear();
    statuses_.clear();
  }

  PrivateRosMaster master_;
  std::optional<ros::NodeHandle> node_;
  std::optional<ros::AsyncSpinner> spinner_;  // after ros::init: it holds a NodeHandle
  ros::Publisher image_pub_, info_pub_, scan_pub_, odom_pub_;
  ros::Subscriber cmd_sub_, status_sub_;
  std::filesystem::path reference_;
  std::optional<ChildProcess> node_process_;
  std::mutex mutex_;
  std::vector<geometry_msgs::Twist> twists_;
  std::vector<nlohmann::json> statuses_;
};

bool is_zero(const geometry_msgs::Twist& twist) {
  return twist.linear.x == 0.0 && twist.linear.y == 0.0 && twist.angular.z == 0.0;
}

TEST_F(NavigatorNodeTest, TurnsToSearchForAPosterOutOfViewAndStopsWhenOdometryGoesStale) {
  start_node();
  publish(2.0, true, true, true);
  const std::vector<geometry_msgs::Twist> fresh = twists();
  ASSERT_FALSE(fresh.empty()) << "no Twist on cmd_vel";
  // The poster was never seen: the search behaviour turns on the spot at search.turn_rate (0.3 rad/s).
  EXPECT_NEAR(fresh.back().angular.z, 0.3, 1e-6);
  EXPECT_EQ(fresh.back().linear.x, 0.0);
  EXPECT_EQ(statuses().back().at("behavior"), "search");

  forget_messages();
  publish(1.0, true, true, false);  // the base stops publishing odometry
  const std::vector<geometry_msgs::Twist> stale = twists();
  ASSERT_FALSE(stale.empty());
  EXPECT_TRUE(is_zero(stale.back())) << "ω = " << stale.back().angular.z;
  EXPECT_THAT(statuses().back().at("note").get<std::string>(), ::testing::HasSubstr("odometry"));
}

TEST_F(NavigatorNodeTest, StopsWhenTheLaserGoesStale) {
  start_node();
  publish(1.5, true, true, true);
  forget_messages();
  publish(1.0, true, false, true);
  const std::vector<geometry_msgs::Twist> stale = twists();
  ASSERT_FALSE(stale.empty());
  EXPECT_TRUE(is_zero(stale.back())) << "ω = " << stale.back().angular.z;
  EXPECT_THAT(statuses().back().at("note").get<std::string>(), ::testing::HasSubstr("laser scan"));
}

TEST_F(NavigatorNodeTest, StopsWhenImagesStopComing) {
  start_node();
  publish(1.5, true, true, true);
  forget_messages();
  publish(1.0, false, true, true);  // the camera driver died; the watchdog notices within image_timeout (0.5 s)
  const std::vector<geometry_msgs::Twist> stale = twists();
  ASSERT_FALSE(stale.empty()) << "nothing on cmd_vel while the camera was silent";
  EXPECT_TRUE(is_zero(stale.back()));
  EXPECT_THAT(statuses().back().at("note").get<std::string>(), ::testing::HasSubstr("camera image"));
}

TEST_F(NavigatorNodeTest, CancelStopsTheRobotAndStartResumes) {
  start_node();
  publish(1.5, true, true, true);
  std_srvs::Trigger cancel;
  ASSERT_TRUE(ros::service::call("/vsnav/cancel", cancel));
  EXPECT_TRUE(cancel.response.success);
  forget_messages();
  publish(0.5, true, true, true);
  EXPECT_TRUE(twists().empty() || is_zero(twists().back())) << "a cancelled mission still commands the base";

  std_srvs::Trigger start;
  ASSERT_TRUE(ros::service::call("/vsnav/start", start));
  EXPECT_TRUE(start.response.success) << start.response.message;
  forget_messages();
  publish(1.0, true, true, true);
  ASSERT_FALSE(twists().empty());
  EXPECT_NEAR(twists().back().angular.z, 0.3, 1e-6);
}

// The processes whose command line names `text` (the install prefix of a test: nothing else has it).
std::vector<std::string> processes_naming(const std::string& text) {
  std::vector<std::string> found;
  for (const std::filesystem::directory_entry& entry : std::filesystem::directory_iterator("/proc")) {
    std::ifstream file(entry.path() / "cmdline");
    const std::string cmdline((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    if (cmdline.find(text) != std::string::npos && entry.path().filename() != std::to_string(::getpid())) {
      found.push_back(entry.path().filename().string());
    }
  }
  return found;
}

// Until the master knows the node `name` (20 s at most).
bool wait_for_master_node(const std::string& name) {
  const auto end = std::chrono::steady_clock::now() + 20s;
  while (std::chrono::steady_clock::now() < end) {
    std::vector<std::string> nodes;
    if (ros::master::getNodes(nodes) && std::find(nodes.begin(), nodes.end(), name) != nodes.end()) {
      return true;
    }
    std::this_thread::sleep_for(50ms);
  }
  return false;
}

TEST_F(NavigatorNodeTest, RoslaunchStartsTheInstalledPackagesNodeAndStopsItWithTheLaunch) {
  // The ROS package as a user installs it (component ros: package.xml, lib/vsnav/vsnav_ros, the launch file).
  const std::filesystem::path prefix = master_.home() / "install";
  {
    ChildProcess install({VSNAV_CMAKE_COMMAND, "--install", VSNAV_BUILD_DIR, "--prefix", prefix.string(),
                          "--component", "ros"});
    ASSERT_EQ(install.wait_exit(60s), 0) << "cmake --install --component ros failed";
  }
  ASSERT_TRUE(std::filesystem::is_regular_file(prefix / "share/vsnav/package.xml"));
  ASSERT_TRUE(std::filesystem::is_regular_file(prefix / "lib/vsnav/vsnav_ros"));
  ::setenv("ROS_PACKAGE_PATH", (prefix / "share").c_str(), 1);
  ::setenv("CMAKE_PREFIX_PATH", prefix.c_str(), 1);
  {
    // rosout started here, not by roslaunch: roslaunch gives the nodes it starts sessions of their own, out of
    // reach of the group this test stops. The node itself dies with roslaunch (setpriv --pdeathsig KILL).
    ChildProcess rosout({VSNAV_PROGRAM_ROSOUT});
    ASSERT_TRUE(wait_for_master_node("/rosout")) << "rosout did not register";
    ChildProcess launch({vsnav::testutil::kSystemPython, VSNAV_PROGRAM_ROSLAUNCH, "vsnav", "vsnav.launch",
                         "reference_image:=" + reference_.string(),
                         "reference_corners:=160,120,480,120,480,360,160,360", "image:=/camera/image_raw",
                         std::string("launch_prefix:=") + VSNAV_PROGRAM_SETPRIV + " --pdeathsig KILL"});
    ASSERT_TRUE(launch.started());
    wait_for_node();
    publish(1.5, true, true, true);
    const std::vector<geometry_msgs::Twist> commands = twists();
    ASSERT_FALSE(commands.empty()) << "no Twist on cmd_vel from the launched node";
    EXPECT_NEAR(commands.back().angular.z, 0.3, 1e-6);  // the search turn: the poster is not in view
    EXPECT_FALSE(processes_naming(prefix.string()).empty());
  }
  EXPECT_THAT(processes_naming(prefix.string()), ::testing::IsEmpty()) << "the launched node outlived roslaunch";
}

TEST(NavigatorNodeStartup, ExitsWithAMessageWithoutAReferenceImage) {
  PrivateRosMaster master;
  ASSERT_TRUE(master.started());
  std::this_thread::sleep_for(500ms);
  ChildProcess node({VSNAV_ROS_NODE_EXECUTABLE, "__name:=vsnav"});
  ASSERT_TRUE(node.started());
  EXPECT_EQ(node.wait_exit(20s), 2);
}

}  // namespace
