#pragma once

// A laser driver that hangs behind a live wrapper keeps publishing its last scan with new stamps: the stamps say
// the data is fresh, the ranges say it is not. A real scan is never the same bit for bit as the one before
// while the robot moves (the range noise of every beam), so `scans_to_freeze` scans in a row with the same ranges,
// the robot moving between them, mean a frozen driver (docs/reliability.md, "Sensor faults").

#include <vector>

#include "vsnav/laser/laser_scan.hpp"

namespace vsnav::laser {

class FrozenScanDetector {
 public:
  /// `scans_to_freeze` (≥ 2): how many identical scans in a row (the first one included) mean a frozen
  /// driver; throws InputError otherwise.
  explicit FrozenScanDetector(int scans_to_freeze);

  /// Takes the next scan; `robot_moved`: the robot moved since the previous one (odometry). Returns whether
  /// the scan is new data: false when its ranges are the previous scan's bit for bit (it holds nothing new,
  /// whatever its stamp). Identical scans count towards the freeze only while the robot moves, and only when
  /// they hold a valid return (an empty room beyond range_max looks the same from everywhere); a scan that
  /// differs ends the freeze.
  bool update(const LaserScan& scan, bool robot_moved);

  /// The last `scans_to_freeze` scans were the same while the robot moved, and none differed since.
  bool frozen() const { return frozen_; }
  /// How many scans in a row were the same as the first of them, counted as above (0 after a new one).
  int repeats() const { return repeats_; }

 private:
  int scans_to_freeze_;
  std::vector<double> last_ranges_;
  bool have_last_ = false;
  int repeats_ = 0;
  bool frozen_ = false;
};

}  // namespace vsnav::laser
