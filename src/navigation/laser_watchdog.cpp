#include "vsnav/navigation/laser_watchdog.hpp"

namespace vsnav::navigation {

LaserWatchdog::LaserWatchdog(double laser_timeout, int frozen_scans)
    : laser_timeout_(laser_timeout), frozen_scans_(frozen_scans) {}

bool LaserWatchdog::admit(const laser::LaserScan& scan, const geometry::Pose2& odom_T_robot) {
  if (last_scan_stamp_ && scan.stamp <= *last_scan_stamp_) {
    return false;  // the laser's age keeps growing until a fresh scan comes
  }
  const geometry::Pose2& before = odom_T_robot_at_last_scan_;
  const bool moved = !(odom_T_robot.x == before.x && odom_T_robot.y == before.y && odom_T_robot.theta == before.theta);
  laser::validate(scan);
  const bool new_ranges = frozen_scans_.update(scan, moved);
  last_scan_stamp_ = scan.stamp;
  odom_T_robot_at_last_scan_ = odom_T_robot;
  return new_ranges;
}

LaserHealth LaserWatchdog::health(double stamp) const {
  LaserHealth health;
  health.frozen = frozen_scans_.frozen();
  health.ok = last_scan_stamp_ && !health.frozen && stamp - *last_scan_stamp_ <= laser_timeout_;
  return health;
}

}  // namespace vsnav::navigation
