#pragma once

// The node's logic without ROS (tested without a master): the mission's state (idle, running, reached, failed),
// the navigator, the sensor cache, and what to publish after each message — the command, the status and the
// tick to draw. Stale or missing data → a zero command and a status saying why. The ROS shell
// (navigator_node.cpp) only converts messages and publishes. C++17 header (the shell is C++17: ROS 1's headers
// do not compile as C++20); the navigator lives behind a pointer to an implementation.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "vsnav/geometry/pinhole_camera.hpp"
#include "vsnav/laser/laser_scan.hpp"
#include "vsnav/navigation/sensor_frame.hpp"
#include "vsnav/navigation/tick_report.hpp"
#include "vsnav_ros/tick_drawing.hpp"

namespace vsnav::ros_adapter {

/// The node's private parameters as read (docs/ros.md has the table); NavigatorSession checks them.
struct NodeParameters {
  std::string config_file;               //!< `~config`: navigator parameters, a YAML map (may be empty)
  std::vector<std::string> assignments;  //!< `~set`: ["key=value", ...] over the file
  std::string reference_image;           //!< `~reference_image`: the camera's view at the goal (or ~route)
  std::vector<double> reference_corners;  //!< `~reference_corners` [px]: x1,y1,...,x4,y4 of the poster in it
  std::string route;                     //!< `~route`: a route folder (vsnav teach) instead of one reference
  std::vector<double> poster_size;       //!< `~poster_size` [m]: width, height (optional: known-target estimation)
  double camera_x = 0.1;                 //!< `~camera_x` [m] optical centre ahead of base_link (thesis robot)
  double camera_y = 0.0;                 //!< `~camera_y` [m] to its left
  double camera_z = 0.9;                 //!< `~camera_z` [m] above the floor
  double camera_tilt = 0.0;              //!< `~camera_tilt` [rad] down from level
  double laser_x = 0.0;                  //!< `~laser_x` [m] the laser ahead of base_link
  double laser_y = 0.0;                  //!< `~laser_y` [m] to its left
  double laser_yaw = 0.0;                //!< `~laser_yaw` [rad] its x axis from base_link's, counter-clockwise
  double odom_timeout = 0.25;            //!< `~odom_timeout` [s] older odometry stops the robot
  double image_timeout = 0.5;            //!< `~image_timeout` [s] no image this long stops the robot
  bool autostart = true;                 //!< `~autostart`: run the mission from the start, without ~start
};

/// What the node publishes after a message.
struct SessionOutput {
  navigation::Command command;                //!< on cmd_vel
  std::string status;                         //!< on ~status (JSON)
  std::optional<navigation::TickReport> tick;  //!< the tick that ran, for the markers
  TickDrawing drawing;                        //!< its polylines
};

/// The answer of a mission service (std_srvs/Trigger) and what to publish then.
struct ServiceOutcome {
  bool success = false;
  std::string message;
  SessionOutput output;
};

class NavigatorSession {
 public:
  /// Reads the configuration, the reference image (or the route) and the mounts. Throws ConfigError naming the
  /// parameter (`~reference_corners: ...`, `~route: ...`, `navigator.avoidance.d0: ...`; a route folder's own
  /// errors name its key and file), InputError for an image that cannot be read.
  explicit NavigatorSession(const NodeParameters& parameters);
  ~NavigatorSession();
  NavigatorSession(const NavigatorSession&) = delete;
  NavigatorSession& operator=(const NavigatorSession&) = delete;

  void on_camera(const geometry::PinholeCamera& camera);
  void on_scan(laser::LaserScan scan);
  void on_odometry(const navigation::OdometryReading& reading);

  /// One tick on an 8-bit grey image stamped `stamp`, received at the node's ROS time `now`; nothing to publish
  /// while the mission is not running.
  std::optional<SessionOutput> on_image(const cv::Mat& grey, double stamp, double now);

  /// At the node's ROS time `now`: a zero command while a running mission receives no images.
  std::optional<SessionOutput> on_watchdog(double now);

  ServiceOutcome start();   //!< runs an idle mission; refused once it reached its goal or failed (reset first)
  ServiceOutcome cancel();  //!< stops the robot and leaves the mission idle; start resumes it
  ServiceOutcome reset();   //!< forgets the mission and the sensors: the next tick starts a new one

  std::string state() const;  //!< "idle", "running", "reached", "failed"

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vsnav::ros_adapter
