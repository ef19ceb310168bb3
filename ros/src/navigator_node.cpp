#include "vsnav_ros/navigator_node.hpp"

#include <std_msgs/String.h>
#include <visualization_msgs/MarkerArray.h>

#include <sstream>

#include "vsnav/error.hpp"
#include "vsnav_ros/message_conversions.hpp"
#include "vsnav_ros/status_json.hpp"

namespace vsnav::ros_adapter {

namespace {

constexpr double kWatchdogPeriod = 0.1;  // [s] of ROS time between checks for missing images

// A list parameter given as a YAML list ([1, 2, 3]) or as text ("1,2,3", what `_name:=...` on a command line gives).
std::vector<double> number_list(const ros::NodeHandle& node, const std::string& name) {
  XmlRpc::XmlRpcValue value;
  if (!node.getParam(name, value)) {
    return {};
  }
  std::vector<double> numbers;
  if (value.getType() == XmlRpc::XmlRpcValue::TypeArray) {
    for (int i = 0; i < value.size(); ++i) {
      XmlRpc::XmlRpcValue& item = value[i];
      if (item.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
        numbers.push_back(static_cast<double>(item));
      } else if (item.getType() == XmlRpc::XmlRpcValue::TypeInt) {
        numbers.push_back(static_cast<int>(item));
      } else {
        throw ConfigError("~" + name, "must be a list of numbers");
      }
    }
    return numbers;
  }
  if (value.getType() != XmlRpc::XmlRpcValue::TypeString) {
    throw ConfigError("~" + name, "must be a list of numbers, or the numbers in a text separated by commas");
  }
  std::stringstream text(static_cast<std::string>(value));
  std::string item;
  while (std::getline(text, item, ',')) {
    try {
      numbers.push_back(std::stod(item));
    } catch (const std::exception&) {
      throw ConfigError("~" + name, "'" + item + "' is not a number");
    }
  }
  return numbers;
}

void read_number(const ros::NodeHandle& node, const std::string& name, double& value) {
  XmlRpc::XmlRpcValue parameter;
  if (!node.getParam(name, parameter)) {
    return;
  }
  if (parameter.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
    value = static_cast<double>(parameter);
  } else if (parameter.getType() == XmlRpc::XmlRpcValue::TypeInt) {
    value = static_cast<int>(parameter);
  } else {
    throw ConfigError("~" + name, "must be a number");
  }
}

}  // namespace

NodeParameters read_node_parameters(const ros::NodeHandle& private_node) {
  NodeParameters p;
  private_node.getParam("config", p.config_file);
  private_node.getParam("set", p.assignments);
  private_node.getParam("reference_image", p.reference_image);
  p.reference_corners = number_list(private_node, "reference_corners");
  private_node.getParam("route", p.route);
  p.poster_size = number_list(private_node, "poster_size");
  for (const auto& [name, value] : {std::pair<const char*, double*>{"camera_x", &p.camera_x},
                                    {"camera_y", &p.camera_y},
                                    {"camera_z", &p.camera_z},
                                    {"camera_tilt", &p.camera_tilt},
                                    {"laser_x", &p.laser_x},
                                    {"laser_y", &p.laser_y},
                                    {"laser_yaw", &p.laser_yaw},
                                    {"odom_timeout", &p.odom_timeout},
                                    {"image_timeout", &p.image_timeout}}) {
    read_number(private_node, name, *value);
  }
  private_node.getParam("autostart", p.autostart);
  return p;
}

NavigatorNode::NavigatorNode(ros::NodeHandle node, ros::NodeHandle private_node, const NodeParameters& parameters)
    : session_(parameters) {
  private_node.param<std::string>("base_frame", base_frame_, "base_link");
  cmd_pub_ = node.advertise<geometry_msgs::Twist>("cmd_vel", 1);
  status_pub_ = private_node.advertise<std_msgs::String>("status", 10);
  markers_pub_ = private_node.advertise<visualization_msgs::MarkerArray>("markers", 1);
  info_sub_ = node.subscribe("camera/camera_info", 1, &NavigatorNode::on_camera_info, this);
  // Queues of one: the navigator wants the newest data; an image that waited is dropped rather than acted on.
  image_sub_ = node.subscribe("camera/image_raw", 1, &NavigatorNode::on_image, this);
  scan_sub_ = node.subscribe("scan", 1, &NavigatorNode::on_scan, this);
  odom_sub_ = node.subscribe("odom", 5, &NavigatorNode::on_odometry, this);
  start_srv_ = private_node.advertiseService("start", &NavigatorNode::on_start, this);
  cancel_srv_ = private_node.advertiseService("cancel", &NavigatorNode::on_cancel, this);
  reset_srv_ = private_node.advertiseService("reset", &NavigatorNode::on_reset, this);
  watchdog_ = node.createTimer(ros::Duration(kWatchdogPeriod), &NavigatorNode::on_watchdog, this);
}

void NavigatorNode::publish(const SessionOutput& output) {
  cmd_pub_.publish(to_twist(output.command));
  std_msgs::String status;
  status.data = output.status;
  status_pub_.publish(status);
  if (output.tick && markers_pub_.getNumSubscribers() > 0) {
    markers_pub_.publish(tick_markers(*output.tick, output.drawing, {base_frame_, output.tick->stamp}));
  }
}

void NavigatorNode::on_camera_info(const sensor_msgs::CameraInfo::ConstPtr& message) {
  try {
    session_.on_camera(camera_from_info(*message));
  } catch (const InputError& e) {
    ROS_WARN_THROTTLE(5.0, "vsnav: camera_info dropped: %s", e.what());
  }
}

void NavigatorNode::on_scan(const sensor_msgs::LaserScan::ConstPtr& message) {
  try {
    session_.on_scan(from_message(*message));
  } catch (const InputError& e) {
    ROS_WARN_THROTTLE(5.0, "vsnav: scan dropped: %s", e.what());
  }
}

void NavigatorNode::on_odometry(const nav_msgs::Odometry::ConstPtr& message) {
  try {
    session_.on_odometry(from_message(*message));
  } catch (const InputError& e) {
    ROS_WARN_THROTTLE(5.0, "vsnav: odometry dropped: %s", e.what());
  }
}

void NavigatorNode::on_image(const sensor_msgs::Image::ConstPtr& message) {
  const double stamp = message->header.stamp.toSec();
  const double now = ros::Time::now().toSec();
  std::optional<SessionOutput> output;
  try {
    output = session_.on_image(grey_image(*message), stamp, now);
  } catch (const InputError& e) {
    // An image it cannot read (an unsupported encoding): the robot stands still and the status says why.
    ROS_ERROR_THROTTLE(5.0, "vsnav: %s", e.what());
    SessionOutput stopped;
    stopped.status = idle_status_json(stamp, session_.state(), e.what());
    output = stopped;
  }
  if (output) {
    publish(*output);
  }
}

void NavigatorNode::on_watchdog(const ros::TimerEvent& /*event*/) {
  if (const std::optional<SessionOutput> output = session_.on_watchdog(ros::Time::now().toSec())) {
    publish(*output);
  }
}

bool NavigatorNode::answer(const ServiceOutcome& outcome, std_srvs::Trigger::Response& response) {
  publish(outcome.output);
  response.success = outcome.success;
  response.message = outcome.message;
  return true;
}

bool NavigatorNode::on_start(std_srvs::Trigger::Request& /*request*/, std_srvs::Trigger::Response& response) {
  return answer(session_.start(), response);
}

bool NavigatorNode::on_cancel(std_srvs::Trigger::Request& /*request*/, std_srvs::Trigger::Response& response) {
  return answer(session_.cancel(), response);
}

bool NavigatorNode::on_reset(std_srvs::Trigger::Request& /*request*/, std_srvs::Trigger::Response& response) {
  return answer(session_.reset(), response);
}

}  // namespace vsnav::ros_adapter
