#pragma once

// The vsnav_ros node's ROS side (docs/ros.md): subscriptions (camera image and camera_info, laser scan,
// odometry), publications (cmd_vel, ~status, ~markers), the mission services (~start, ~cancel, ~reset) and a
// watchdog timer on ROS time. Every decision is NavigatorSession's; this class converts and publishes. C++17: ROS
// 1's headers do not compile as C++20.

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>
#include <std_srvs/Trigger.h>

#include <string>

#include "vsnav_ros/navigator_session.hpp"

namespace vsnav::ros_adapter {

/// The node's private parameters; ConfigError naming the parameter for a value of the wrong type.
NodeParameters read_node_parameters(const ros::NodeHandle& private_node);

class NavigatorNode {
 public:
  /// Throws as NavigatorSession does.
  NavigatorNode(ros::NodeHandle node, ros::NodeHandle private_node, const NodeParameters& parameters);

 private:
  void on_camera_info(const sensor_msgs::CameraInfo::ConstPtr& message);
  void on_scan(const sensor_msgs::LaserScan::ConstPtr& message);
  void on_odometry(const nav_msgs::Odometry::ConstPtr& message);
  void on_image(const sensor_msgs::Image::ConstPtr& message);
  void on_watchdog(const ros::TimerEvent& event);
  bool on_start(std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);
  bool on_cancel(std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);
  bool on_reset(std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);
  void publish(const SessionOutput& output);
  bool answer(const ServiceOutcome& outcome, std_srvs::Trigger::Response& response);

  NavigatorSession session_;
  std::string base_frame_;
  ros::Subscriber image_sub_, info_sub_, scan_sub_, odom_sub_;
  ros::Publisher cmd_pub_, status_pub_, markers_pub_;
  ros::ServiceServer start_srv_, cancel_srv_, reset_srv_;
  ros::Timer watchdog_;
};

}  // namespace vsnav::ros_adapter
