#pragma once

// Scans of the thesis's Hokuyo URG-04LX as the navigation tests build them by hand: 682 beams over 240°, 0.02 to
// 5 m, every beam at `range` (infinity: nothing in range); and scans the simulator's laser takes of a world.

#include <limits>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/laser/laser_scan.hpp"
#include "vsnav/sim/laser_simulator.hpp"

namespace vsnav::navigation::testscans {

inline laser::LaserScan urg_scan(double stamp, double range = std::numeric_limits<double>::infinity()) {
  laser::LaserScan scan;
  scan.stamp = stamp;
  scan.angle_min = -2.0943951023931953;
  scan.angle_increment = 4.1887902047863905 / 681.0;
  scan.range_min = 0.02;
  scan.range_max = 5.0;
  scan.ranges.assign(682, range);
  return scan;
}

// The scan `laser` takes from `world_T_laser` at `stamp`, without noise.
inline laser::LaserScan simulated_scan(const sim::LaserRayCaster& laser, const geometry::Pose2& world_T_laser,
                                       double stamp) {
  const sim::LaserConfig& config = laser.config();
  laser::LaserScan scan;
  scan.stamp = stamp;
  scan.angle_min = -config.fov / 2.0;
  scan.angle_increment = config.angle_increment();
  scan.range_min = config.range_min;
  scan.range_max = config.range_max;
  scan.ranges = laser.cast(world_T_laser);
  return scan;
}

}  // namespace vsnav::navigation::testscans
