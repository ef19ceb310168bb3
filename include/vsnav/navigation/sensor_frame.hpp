#pragma once

// What the navigator reads and what it commands (DESIGN.md's data flow): one SensorFrame per tick, built by
// an adapter (the simulator, a ROS node, a log replay), and one Command back.

#include <opencv2/core/mat.hpp>
#include <optional>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/geometry/unicycle_velocity.hpp"
#include "vsnav/laser/laser_scan.hpp"

namespace vsnav::navigation {

/// One odometry message (nav_msgs/Odometry's meaning): the pose integrated by the base in its odometry
/// frame and the velocity it measures.
struct OdometryReading {
  double stamp = 0.0;              //!< [s] when the pose was integrated to
  geometry::Pose2 odom_T_robot;    //!< [m, m, rad] the robot in the odometry frame (fixed, arbitrary origin)
  double linear = 0.0;             //!< υ [m/s] measured forward speed
  double angular = 0.0;            //!< ω [rad/s] measured turn rate, > 0 counter-clockwise
};

/// The latest data of each sensor that arrived since the previous tick; absent when a sensor gave nothing.
struct SensorFrame {
  double stamp = 0.0;                   //!< [s] the tick's time; strictly increasing from tick to tick
  std::optional<cv::Mat> image;         //!< 8-bit grey image of the (left) camera, taken at `stamp`
  std::optional<laser::LaserScan> scan;  //!< the latest laser scan (its own stamp says when it was taken)
  std::optional<OdometryReading> odom;   //!< the latest odometry reading
  std::optional<cv::Mat> stereo;        //!< 8-bit grey right image of a stereo pair, taken with `image`
};

/// The velocity command of the differential-drive base.
using Command = geometry::UnicycleVelocity;

/// Throws InputError for a frame the navigator cannot take: a stamp that is not finite or not after
/// `previous_stamp`, an image that is not 8-bit grey.
void check_frame(const SensorFrame& frame, const std::optional<double>& previous_stamp);

}  // namespace vsnav::navigation
