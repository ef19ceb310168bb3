#pragma once

// Whether the laser can be trusted on this tick. A real driver hangs, drops out or repeats itself: a scan no
// newer than the last one is not new data, nor is one with the last one's ranges bit for bit under a new stamp;
// a few of those in a row while the robot moves are a frozen driver (laser::FrozenScanDetector), and no fresh
// scan within safety.laser_timeout is a stale laser. The behaviour machine holds the robot in safe-stop while
// either lasts.

#include <optional>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/laser/frozen_scan_detector.hpp"
#include "vsnav/laser/laser_scan.hpp"

namespace vsnav::navigation {

struct LaserHealth {
  bool ok = false;      //!< a scan newer than the laser timeout has come, and the laser is not frozen
  bool frozen = false;  //!< the last scans had the same ranges bit for bit while the robot moved
};

class LaserWatchdog {
 public:
  /// `laser_timeout` [s] > 0, `frozen_scans` ≥ 2 (SafetyParams).
  LaserWatchdog(double laser_timeout, int frozen_scans);

  /// Takes the tick's scan with the robot's pose on this tick: whether the obstacle model should take it (it is
  /// newer than the last scan and holds new ranges). Throws InputError (laser::validate) for a newer scan that
  /// cannot be interpreted, before anything of it is kept.
  bool admit(const laser::LaserScan& scan, const geometry::Pose2& odom_T_robot);

  /// The laser's health at `stamp` [s], the tick's time.
  LaserHealth health(double stamp) const;

  /// Whether any scan has been admitted or repeated since the start.
  bool has_scan() const { return last_scan_stamp_.has_value(); }

 private:
  double laser_timeout_;
  laser::FrozenScanDetector frozen_scans_;
  std::optional<double> last_scan_stamp_;
  geometry::Pose2 odom_T_robot_at_last_scan_;  // to tell whether the robot moved between two scans
};

}  // namespace vsnav::navigation
