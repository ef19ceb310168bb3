#pragma once

// The node's memory of its sensors between ticks: the latest scan and odometry reading, joined with each
// camera image into the navigator's SensorFrame (one tick per image, as in the simulator), and the check that
// keeps a robot with stale or missing data still. A tick's time is its image's stamp, and the sensors' ages are
// differences of stamps. Only the watchdog, which must notice that nothing arrives, reads the node's ROS clock
// (the bag's clock under /use_sim_time): it compares the time an image was received with the time now, both on
// that clock, so that a camera whose clock is offset from the node's does not look stale.

#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>

#include "vsnav/laser/laser_scan.hpp"
#include "vsnav/navigation/sensor_frame.hpp"

namespace vsnav::ros_adapter {

struct FreshnessLimits {
  double laser_timeout = 0.35;  //!< [s] a scan older than this at the image's stamp is stale (safety.laser_timeout), > 0
  double odom_timeout = 0.25;   //!< [s] an odometry reading older than this is stale (5 periods of a 20 Hz base), > 0
  double image_timeout = 0.5;   //!< [s] no image for this long stops the robot (7 frames at 15 Hz), > 0
};

/// Throws ConfigError naming the parameter (`~odom_timeout`, ...) unless every limit is finite and > 0.
void validate(const FreshnessLimits& limits);

class SensorCache {
 public:
  explicit SensorCache(const FreshnessLimits& limits);

  void add_scan(laser::LaserScan scan) {
    scan_ = std::move(scan);
    scan_is_new_ = true;
  }
  void add_odometry(const navigation::OdometryReading& reading) {
    odom_ = reading;
    odom_is_new_ = true;
  }

  /// The frame of a tick at `stamp` with `grey`, and the latest scan and odometry reading if they arrived since the
  /// previous frame (SensorFrame's contract: the navigator must not process one scan twice); nothing when the
  /// stamp is not after the previous tick's (a bag looping, time jumping back: reset() the mission).
  std::optional<navigation::SensorFrame> frame_for_image(const cv::Mat& grey, double stamp);

  /// Why a tick at `stamp` must not move the robot, in words (`no odometry received`, `laser scan 0.52 s old
  /// (limit 0.35 s)`, ...); empty when every sensor is fresh.
  std::string stale_data(double stamp) const;

  /// Notes that an image arrived at the node's ROS time `now`.
  void image_received(double now) { last_image_received_ = now; }

  /// Why the robot must stand at the node's ROS time `now` although no tick ran: no image received yet, or none for
  /// longer than image_timeout; empty while images come.
  std::string missing_images(double now) const;

  /// Forgets every reading (a new mission).
  void reset();

  const std::optional<double>& last_image_stamp() const { return last_image_stamp_; }

 private:
  FreshnessLimits limits_;
  std::optional<laser::LaserScan> scan_;
  std::optional<navigation::OdometryReading> odom_;
  bool scan_is_new_ = false;
  bool odom_is_new_ = false;
  std::optional<double> last_image_stamp_;
  std::optional<double> last_image_received_;
};

}  // namespace vsnav::ros_adapter
