#include "vsnav_ros/message_conversions.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "vsnav/error.hpp"

namespace vsnav::ros_adapter {

namespace {

// The yaw of an orientation about z (REP-103: z up), in (−π, π].
double yaw_of(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

// A ROS stamp; vsnav's stamps are seconds as doubles.
::ros::Time ros_time(double stamp) {
  if (!std::isfinite(stamp) || stamp < 0.0) {
    throw InputError("a message stamp must be a finite time ≥ 0 s (is " + std::to_string(stamp) + ")");
  }
  return ::ros::Time(stamp);
}

geometry_msgs::Point point_message(const Eigen::Vector2d& p, double z = 0.0) {
  geometry_msgs::Point point;
  point.x = p.x();
  point.y = p.y();
  point.z = z;
  return point;
}

visualization_msgs::Marker marker(const MarkerSettings& settings, const std::string& ns, int id, int type,
                                  double r, double g, double b) {
  visualization_msgs::Marker m;
  m.header.frame_id = settings.base_frame;
  m.header.stamp = ros_time(settings.stamp);
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = 0.02;  // [m] line width
  m.color.r = static_cast<float>(r);
  m.color.g = static_cast<float>(g);
  m.color.b = static_cast<float>(b);
  m.color.a = 1.0F;
  return m;
}

}  // namespace

laser::LaserScan from_message(const sensor_msgs::LaserScan& message) {
  laser::LaserScan scan;
  scan.stamp = message.header.stamp.toSec();
  scan.range_min = message.range_min;
  scan.range_max = message.range_max;
  scan.ranges.assign(message.ranges.begin(), message.ranges.end());
  scan.angle_min = message.angle_min;
  scan.angle_increment = message.angle_increment;
  if (message.angle_increment < 0.0F && !scan.ranges.empty()) {
    // Clockwise sweep: the last beam, read first, points at angle_min + (n − 1) · increment.
    scan.angle_min = message.angle_min + static_cast<double>(scan.ranges.size() - 1) * message.angle_increment;
    scan.angle_increment = -static_cast<double>(message.angle_increment);
    std::reverse(scan.ranges.begin(), scan.ranges.end());
  }
  laser::validate(scan);
  return scan;
}

cv::Mat grey_image(const sensor_msgs::Image& message) {
  const std::string& encoding = message.encoding;
  int channels = 0;
  int conversion = -1;
  if (encoding == "mono8" || encoding == "8UC1") {
    channels = 1;
  } else if (encoding == "bgr8") {
    channels = 3;
    conversion = cv::COLOR_BGR2GRAY;
  } else if (encoding == "rgb8") {
    channels = 3;
    conversion = cv::COLOR_RGB2GRAY;
  } else if (encoding == "bgra8") {
    channels = 4;
    conversion = cv::COLOR_BGRA2GRAY;
  } else if (encoding == "rgba8") {
    channels = 4;
    conversion = cv::COLOR_RGBA2GRAY;
  } else {
    throw InputError("image: encoding '" + encoding +
                     "' is not supported (mono8, bgr8, rgb8, bgra8, rgba8); convert it, e.g. with image_proc");
  }
  const auto rows = static_cast<std::size_t>(message.height);
  const auto cols = static_cast<std::size_t>(message.width);
  if (rows == 0 || cols == 0 || message.step < cols * static_cast<std::size_t>(channels) ||
      message.data.size() < rows * message.step) {
    throw InputError("image: " + std::to_string(cols) + " × " + std::to_string(rows) + " " + encoding + " with step " +
                     std::to_string(message.step) + " needs " + std::to_string(rows * message.step) +
                     " bytes of data (has " + std::to_string(message.data.size()) + ")");
  }
  // A view of the message's buffer (const_cast: cv::Mat has no read-only header; it is only read), then a copy.
  const cv::Mat view(static_cast<int>(rows), static_cast<int>(cols), CV_8UC(channels),
                     const_cast<std::uint8_t*>(message.data.data()), message.step);
  cv::Mat grey;
  if (conversion < 0) {
    grey = view.clone();
  } else {
    cv::cvtColor(view, grey, conversion);
  }
  return grey;
}

sensor_msgs::Image to_image_message(const cv::Mat& grey, const std::string& frame_id, double stamp) {
  if (grey.empty() || grey.type() != CV_8UC1) {
    throw InputError("to_image_message: the image must be 8-bit grey and not empty");
  }
  sensor_msgs::Image message;
  message.header.frame_id = frame_id;
  message.header.stamp = ros_time(stamp);
  message.height = static_cast<std::uint32_t>(grey.rows);
  message.width = static_cast<std::uint32_t>(grey.cols);
  message.encoding = "mono8";
  message.is_bigendian = 0;
  message.step = static_cast<std::uint32_t>(grey.cols);
  message.data.resize(static_cast<std::size_t>(grey.rows) * static_cast<std::size_t>(grey.cols));
  for (int row = 0; row < grey.rows; ++row) {
    std::copy_n(grey.ptr<std::uint8_t>(row), grey.cols, message.data.begin() + static_cast<std::ptrdiff_t>(row) * grey.cols);
  }
  return message;
}

geometry::PinholeCamera camera_from_info(const sensor_msgs::CameraInfo& message) {
  if (message.width == 0 || message.height == 0) {
    throw InputError("camera_info: the image size is not set (width × height = " + std::to_string(message.width) +
                     " × " + std::to_string(message.height) + ")");
  }
  geometry::CameraIntrinsics intrinsics;
  const bool has_projection = message.P[0] != 0.0 && message.P[5] != 0.0;
  if (has_projection) {
    intrinsics = {message.P[0], message.P[5], message.P[2], message.P[6], message.P[1]};
  } else if (message.K[0] != 0.0 && message.K[4] != 0.0) {
    intrinsics = {message.K[0], message.K[4], message.K[2], message.K[5], message.K[1]};
  } else {
    throw InputError("camera_info: neither P nor K has focal lengths; calibrate the camera (camera_calibration)");
  }
  return geometry::PinholeCamera(intrinsics, static_cast<int>(message.width), static_cast<int>(message.height));
}

sensor_msgs::CameraInfo to_camera_info(const geometry::PinholeCamera& camera, const std::string& frame_id,
                                       double stamp) {
  sensor_msgs::CameraInfo info;
  info.header.frame_id = frame_id;
  info.header.stamp = ros_time(stamp);
  info.width = static_cast<std::uint32_t>(camera.width());
  info.height = static_cast<std::uint32_t>(camera.height());
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);
  const geometry::CameraIntrinsics& k = camera.intrinsics();
  info.K = {k.fu, k.skew, k.uc, 0.0, k.fv, k.vc, 0.0, 0.0, 1.0};
  info.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  info.P = {k.fu, k.skew, k.uc, 0.0, 0.0, k.fv, k.vc, 0.0, 0.0, 0.0, 1.0, 0.0};
  return info;
}

geometry::Pose2 planar_pose(const geometry_msgs::Pose& pose) {
  const double yaw = yaw_of(pose.orientation);
  if (!std::isfinite(pose.position.x) || !std::isfinite(pose.position.y) || !std::isfinite(yaw)) {
    throw InputError("pose: not finite");
  }
  return {pose.position.x, pose.position.y, yaw};
}

navigation::OdometryReading from_message(const nav_msgs::Odometry& message) {
  const geometry_msgs::Pose& pose = message.pose.pose;
  const double yaw = yaw_of(pose.orientation);
  navigation::OdometryReading reading;
  reading.stamp = message.header.stamp.toSec();
  reading.odom_T_robot = {pose.position.x, pose.position.y, yaw};
  reading.linear = message.twist.twist.linear.x;
  reading.angular = message.twist.twist.angular.z;
  if (!std::isfinite(reading.odom_T_robot.x) || !std::isfinite(reading.odom_T_robot.y) || !std::isfinite(yaw) ||
      !std::isfinite(reading.linear) || !std::isfinite(reading.angular)) {
    throw InputError("odometry: the pose or twist is not finite");
  }
  return reading;
}

Eigen::Isometry3d transform_of(const geometry_msgs::TransformStamped& transform) {
  const geometry_msgs::Quaternion& q = transform.transform.rotation;
  const geometry_msgs::Vector3& t = transform.transform.translation;
  const Eigen::Quaterniond rotation(q.w, q.x, q.y, q.z);
  const Eigen::Vector3d translation(t.x, t.y, t.z);
  if (!translation.allFinite() || !rotation.coeffs().allFinite() || rotation.norm() < 1e-6) {
    throw InputError("transform " + transform.header.frame_id + " → " + transform.child_frame_id +
                     ": the translation or the rotation is not finite, or the quaternion has no length");
  }
  Eigen::Isometry3d parent_T_child = Eigen::Isometry3d::Identity();
  parent_T_child.linear() = rotation.normalized().toRotationMatrix();
  parent_T_child.translation() = translation;
  return parent_T_child;
}

nav_msgs::Odometry to_odometry_message(const navigation::OdometryReading& reading, const std::string& odom_frame,
                                       const std::string& base_frame) {
  nav_msgs::Odometry message;
  message.header.frame_id = odom_frame;
  message.header.stamp = ros_time(reading.stamp);
  message.child_frame_id = base_frame;
  message.pose.pose.position.x = reading.odom_T_robot.x;
  message.pose.pose.position.y = reading.odom_T_robot.y;
  message.pose.pose.orientation.z = std::sin(reading.odom_T_robot.theta / 2.0);
  message.pose.pose.orientation.w = std::cos(reading.odom_T_robot.theta / 2.0);
  message.twist.twist.linear.x = reading.linear;
  message.twist.twist.angular.z = reading.angular;
  return message;
}

geometry_msgs::Twist to_twist(const navigation::Command& command) {
  geometry_msgs::Twist twist;
  twist.linear.x = command.linear;
  twist.angular.z = command.angular;
  return twist;
}

visualization_msgs::MarkerArray tick_markers(const navigation::TickReport& tick, const TickDrawing& drawing,
                                             const MarkerSettings& settings) {
  visualization_msgs::MarkerArray array;
  visualization_msgs::Marker clear;
  clear.header.frame_id = settings.base_frame;
  clear.header.stamp = ros_time(settings.stamp);
  clear.action = visualization_msgs::Marker::DELETEALL;
  array.markers.push_back(clear);

  const auto add_line = [&](const std::string& ns, std::size_t id, const Polyline& points, double r, double g,
                            double b) {
    if (points.size() < 2) {
      return;
    }
    visualization_msgs::Marker line =
        marker(settings, ns, static_cast<int>(id), visualization_msgs::Marker::LINE_STRIP, r, g, b);
    for (const Eigen::Vector2d& p : points) {
      line.points.push_back(point_message(p));
    }
    array.markers.push_back(line);
  };
  for (std::size_t i = 0; i < drawing.boundaries.size(); ++i) {
    const bool avoided = tick.avoided_obstacle && *tick.avoided_obstacle == i;
    add_line("boundaries", i, drawing.boundaries[i], avoided ? 1.0 : 0.2, 0.2, avoided ? 0.2 : 1.0);
    if (i < drawing.inner_envelopes.size()) {
      add_line("envelope_d0", i, drawing.inner_envelopes[i], 1.0, 0.6, 0.0);
    }
    if (i < drawing.outer_envelopes.size()) {
      add_line("envelope_d_plus", i, drawing.outer_envelopes[i], 0.6, 0.6, 0.6);
    }
  }
  add_line("predicted_path", 0, drawing.predicted_path, 0.0, 0.8, 0.8);

  if (tick.predicted_collision) {
    visualization_msgs::Marker contact = marker(settings, "predicted_collision", 0,
                                                visualization_msgs::Marker::SPHERE, 1.0, 0.0, 0.0);
    contact.pose.position = point_message(tick.predicted_collision->point);
    contact.scale.x = contact.scale.y = contact.scale.z = 0.1;  // [m]
    array.markers.push_back(contact);
  }

  // An arrow at a pose of the robot's frame, `length` long and `width` thick [m].
  const auto add_arrow = [&](const std::string& ns, std::size_t id, const geometry::Pose2& pose, double length,
                             double width, double r, double g, double b) {
    visualization_msgs::Marker arrow =
        marker(settings, ns, static_cast<int>(id), visualization_msgs::Marker::ARROW, r, g, b);
    arrow.pose.position = point_message(pose.translation());
    arrow.pose.orientation.z = std::sin(pose.theta / 2.0);
    arrow.pose.orientation.w = std::cos(pose.theta / 2.0);
    arrow.scale.x = length;
    arrow.scale.y = width;
    arrow.scale.z = width;
    array.markers.push_back(arrow);
  };
  if (tick.target != navigation::TargetState::absent && tick.goal_T_robot) {
    const bool visible = tick.target == navigation::TargetState::visible;
    add_arrow("target", 0, tick.goal_T_robot->inverse(), 0.4, 0.05, visible ? 0.0 : 1.0, visible ? 0.8 : 0.5, 0.0);
  }
  // The tracked obstacles: each a disc of its radius (magenta moving, grey static) with its id above it, and the
  // moving ones' velocity over 1 s.
  for (const navigation::TrackedObstacle& track : tick.tracks) {
    const double r = track.moving ? 0.9 : 0.5;
    const double b = track.moving ? 0.9 : 0.5;
    visualization_msgs::Marker body =
        marker(settings, "tracks", track.id, visualization_msgs::Marker::CYLINDER, r, 0.3, b);
    body.pose.position = point_message(track.position);
    body.scale.x = body.scale.y = 2.0 * std::max(track.radius, 0.05);
    body.scale.z = 0.05;  // [m] a disc on the floor
    array.markers.push_back(body);
    visualization_msgs::Marker label =
        marker(settings, "track_ids", track.id, visualization_msgs::Marker::TEXT_VIEW_FACING, r, 0.3, b);
    label.pose.position = point_message(track.position);
    label.pose.position.z = 0.4;
    label.scale.z = 0.15;  // [m] text height
    label.text = "#" + std::to_string(track.id);
    array.markers.push_back(label);
    if (track.moving) {
      const double speed = track.velocity.norm();
      add_arrow("track_velocities", static_cast<std::size_t>(track.id),
                {track.position.x(), track.position.y(), std::atan2(track.velocity.y(), track.velocity.x())}, speed,
                0.04, r, 0.3, b);
    }
  }
  // A route's taught key views: the one driven to brighter.
  for (std::size_t i = 0; i < drawing.key_views.size(); ++i) {
    const bool current = i == drawing.leg;
    add_arrow("key_views", i, drawing.key_views[i], 0.3, 0.04, current ? 1.0 : 0.6, current ? 0.7 : 0.4, 0.0);
  }
  return array;
}

}  // namespace vsnav::ros_adapter
