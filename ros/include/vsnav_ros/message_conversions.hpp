#pragma once

// ROS 1 messages ↔ the navigator's types (DESIGN.md: the node is an adapter that builds SensorFrames and applies
// Commands). Pure functions, tested without a master (tests/ros/message_conversions_test.cpp). Frames follow
// REP-103 (base_link: x forward, y left, z up; optical frames: z forward, x right, y down) and REP-105 (odom).
//
// Compiled as C++17 (ros/CMakeLists.txt): ROS 1's message headers and roscpp's serialization use
// std::allocator<T>::rebind, which C++20 removed. This header and its source therefore include only the vsnav
// headers that are C++17 as well; what needs C++20 code (the B-spline, the envelopes) comes in as a TickDrawing.

#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>
#include <visualization_msgs/MarkerArray.h>

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>
#include <string>

#include "vsnav/geometry/pinhole_camera.hpp"
#include "vsnav/geometry/pose2.hpp"
#include "vsnav/laser/laser_scan.hpp"
#include "vsnav/navigation/sensor_frame.hpp"
#include "vsnav/navigation/tick_report.hpp"
#include "vsnav_ros/tick_drawing.hpp"

namespace vsnav::ros_adapter {

/// The scan with its beams in counter-clockwise order: a laser mounted upside down publishes a negative
/// angle_increment, which is the same sweep read backwards. Throws InputError (laser::validate) for a scan that
/// cannot be interpreted.
laser::LaserScan from_message(const sensor_msgs::LaserScan& message);

/// The 8-bit grey image the navigator reads, from mono8, bgr8, rgb8, bgra8 or rgba8 (a copy: the message's
/// buffer is not kept). Throws InputError naming the encoding for another one, and for a step or data size that
/// does not match the image's size.
cv::Mat grey_image(const sensor_msgs::Image& message);

/// The inverse for 8-bit grey images: a mono8 message (for bags and tests).
sensor_msgs::Image to_image_message(const cv::Mat& grey, const std::string& frame_id, double stamp);

/// The pinhole camera of the image the navigator reads: the projection matrix P (the rectified image's
/// intrinsics, image_proc's image_rect) when it is set, else K (an image without distortion). Throws InputError for
/// a camera_info without intrinsics or size.
geometry::PinholeCamera camera_from_info(const sensor_msgs::CameraInfo& message);

/// camera_info of an undistorted pinhole camera (D = 0, R = I, P = [K | 0]).
sensor_msgs::CameraInfo to_camera_info(const geometry::PinholeCamera& camera, const std::string& frame_id, double stamp);

/// The odometry reading: the pose's yaw in the odometry frame (REP-105 odom → base_link), the forward speed and
/// the turn rate of the twist (in base_link). Throws InputError for a non-finite pose.
navigation::OdometryReading from_message(const nav_msgs::Odometry& message);

/// A pose on the floor plane (REP-103, z up): x, y and the yaw of the orientation; InputError when not finite.
geometry::Pose2 planar_pose(const geometry_msgs::Pose& pose);

/// parent_T_child of a tf transform (the child frame's pose in its parent's, as /tf_static carries it), with the
/// quaternion normalised as tf2 does. Throws InputError naming the child frame for a translation or quaternion that
/// is not finite, and for a quaternion too short to give a direction (length < 1e-6).
Eigen::Isometry3d transform_of(const geometry_msgs::TransformStamped& transform);

nav_msgs::Odometry to_odometry_message(const navigation::OdometryReading& reading, const std::string& odom_frame,
                                       const std::string& base_frame);

/// cmd_vel: υ along base_link's x, ω about its z.
geometry_msgs::Twist to_twist(const navigation::Command& command);

/// The header of every marker of a tick.
struct MarkerSettings {
  std::string base_frame = "base_link";  //!< frame of every marker (the tick's robot frame)
  double stamp = 0.0;                    //!< [s] header stamp of every marker
};

/// rviz markers of a tick, in the robot frame: every obstacle boundary (B-spline, namespace "boundaries"; red: the
/// one avoided), its envelopes ξ₀ and ξ₊ ("envelope_d0", "envelope_d_plus"), the path under the command over the
/// prediction horizon ("predicted_path"), the predicted contact point ("predicted_collision") and the goal where
/// the tracked or virtual target puts it ("target": green tracked, orange virtual), the tracked obstacles (issue #23:
/// "tracks", a disc of each one's radius, magenta moving and grey static; "track_ids", its id; "track_velocities",
/// a moving one's velocity over 1 s). Starts with a DELETEALL, so that obstacles that left the scan leave rviz.
visualization_msgs::MarkerArray tick_markers(const navigation::TickReport& tick, const TickDrawing& drawing,
                                             const MarkerSettings& settings);

}  // namespace vsnav::ros_adapter
