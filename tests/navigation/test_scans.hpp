#pragma once

// Scans of the thesis's Hokuyo URG-04LX as the navigation tests build them by hand: 682 beams over 240°, 0.02 to
// 5 m, every beam at `range` (infinity: nothing in range).

#include <limits>

#include "vsnav/laser/laser_scan.hpp"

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

}  // namespace vsnav::navigation::testscans
