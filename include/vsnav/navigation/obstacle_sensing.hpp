#pragma once

// The sense stage's obstacles (THESIS §4): the obstacle model of the latest scan that holds new data, kept in the
// frame of the robot when that scan was taken; the points of earlier scans that it cannot see (LocalObstacleMemory);
// where the laser has looked (SeenSpace); the laser's health (LaserWatchdog); and, with tracking, the obstacles that
// move (ObstacleTracker).

#include <Eigen/Core>
#include <optional>
#include <span>
#include <vector>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/laser/laser_scan.hpp"
#include "vsnav/laser/local_obstacle_memory.hpp"
#include "vsnav/laser/seen_space.hpp"
#include "vsnav/laser/obstacle_model.hpp"
#include "vsnav/laser/obstacle_tracker.hpp"
#include "vsnav/navigation/laser_watchdog.hpp"
#include "vsnav/navigation/motion_estimate.hpp"
#include "vsnav/navigation/navigator_config.hpp"
#include "vsnav/navigation/tick_report.hpp"

namespace vsnav::navigation {

/// What the rest of the tick knows of the obstacles.
struct ObstacleView {
  const laser::ObstacleModel* obstacles = nullptr;  //!< in the scan's frame; null until a scan has come
  /// Obstacle points of earlier scans that the model's scan did not see again, in its frame, as one group (the
  /// robot's blind sector, the shadow of a nearer obstacle); null until a scan has come
  const laser::PointGroups* remembered = nullptr;
  const laser::SeenSpace* seen_space = nullptr;  //!< where the laser has looked; null until a scan has come
  /// [m/s] each cluster's velocity in the scan's frame (tracking.enabled: a moving track's, else zero); empty
  /// without tracking
  std::span<const Eigen::Vector2d> velocities;
  const std::vector<laser::Track>* tracks = nullptr;  //!< the tracker's tracks (odometry frame); null without tracking
  geometry::Pose2 odom_T_scan;                      //!< the robot when the model's scan was taken
  geometry::Pose2 scan_T_robot;                     //!< the robot now, in that frame
  LaserHealth laser;

  /// De Boor control points of every obstacle's boundary [m], in the robot frame now (TickReport).
  std::vector<std::vector<Eigen::Vector2d>> boundaries_in_robot_frame() const;
  /// The confirmed tracks in the frame of the robot at `odom_T_robot` (TickReport); none without tracking.
  std::vector<TrackedObstacle> tracks_in_robot_frame(const geometry::Pose2& odom_T_robot) const;
};

class ObstacleSensing {
 public:
  /// `tracking`: a tracker is run on every scan's clusters (else nothing is tracked).
  ObstacleSensing(const laser::ObstacleModelParams& laser, const geometry::Pose2& robot_T_laser,
                  const SafetyParams& safety, const std::optional<laser::TrackingParams>& tracking = std::nullopt);

  /// Takes the tick's scan, if any; `stamp` [s] is the tick's. Throws InputError for a scan that cannot be
  /// interpreted. The view holds a pointer into this object: valid until the next update.
  ObstacleView update(const std::optional<laser::LaserScan>& scan, double stamp, const MotionEstimate& motion);

 private:
  void remember(const laser::LaserScan& scan);
  void track(const laser::LaserScan& scan);

  laser::ObstacleModel obstacles_;
  laser::LocalObstacleMemory memory_;
  laser::SeenSpace seen_space_;
  std::vector<Eigen::Vector2d> odom_points_;  // reused: the model's points in the odometry frame
  laser::PointGroups remembered_;             // the memory's older points in the frame of the model's scan
  LaserWatchdog watchdog_;
  std::optional<laser::ObstacleTracker> tracker_;
  std::vector<Eigen::Vector2d> velocities_;  // per cluster of the model's scan, in its frame
  geometry::Pose2 odom_T_scan_;
};

}  // namespace vsnav::navigation
