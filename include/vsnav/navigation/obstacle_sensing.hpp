#pragma once

// The sense stage's obstacles (THESIS §4): the obstacle model of the latest scan that holds new data, kept in the
// frame of the robot when that scan was taken, and the laser's health (LaserWatchdog).

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/laser/laser_scan.hpp"
#include "vsnav/laser/obstacle_model.hpp"
#include "vsnav/navigation/laser_watchdog.hpp"
#include "vsnav/navigation/motion_estimate.hpp"
#include "vsnav/navigation/navigator_config.hpp"

namespace vsnav::navigation {

/// What the rest of the tick knows of the obstacles.
struct ObstacleView {
  const laser::ObstacleModel* obstacles = nullptr;  //!< in the scan's frame; null until a scan has come
  geometry::Pose2 odom_T_scan;                      //!< the robot when the model's scan was taken
  geometry::Pose2 scan_T_robot;                     //!< the robot now, in that frame
  LaserHealth laser;

  /// De Boor control points of every obstacle's boundary [m], in the robot frame now (TickReport).
  std::vector<std::vector<Eigen::Vector2d>> boundaries_in_robot_frame() const;
};

class ObstacleSensing {
 public:
  ObstacleSensing(const laser::ObstacleModelParams& laser, const geometry::Pose2& robot_T_laser,
                  const SafetyParams& safety);

  /// Takes the tick's scan, if any; `stamp` [s] is the tick's. Throws InputError for a scan that cannot be
  /// interpreted. The view holds a pointer into this object: valid until the next update.
  ObstacleView update(const std::optional<laser::LaserScan>& scan, double stamp, const MotionEstimate& motion);

 private:
  laser::ObstacleModel obstacles_;
  LaserWatchdog watchdog_;
  geometry::Pose2 odom_T_scan_;
};

}  // namespace vsnav::navigation
