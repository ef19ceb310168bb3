#include "vsnav/laser/frozen_scan_detector.hpp"

#include <algorithm>
#include <cstring>
#include <string>

#include "vsnav/error.hpp"

namespace vsnav::laser {

FrozenScanDetector::FrozenScanDetector(int scans_to_freeze) : scans_to_freeze_(scans_to_freeze) {
  if (scans_to_freeze < 2) {
    throw InputError("FrozenScanDetector: scans_to_freeze must be >= 2, got " + std::to_string(scans_to_freeze));
  }
}

bool FrozenScanDetector::update(const LaserScan& scan, bool robot_moved) {
  // Bit for bit: NaN ranges compare equal to themselves here, as a driver repeating them would.
  const bool same = have_last_ && scan.ranges.size() == last_ranges_.size() &&
                    std::memcmp(scan.ranges.data(), last_ranges_.data(), scan.ranges.size() * sizeof(double)) == 0;
  if (!same) {
    last_ranges_ = scan.ranges;
    have_last_ = true;
    repeats_ = 0;
    frozen_ = false;
    return true;
  }
  const bool holds_a_return = std::any_of(scan.ranges.begin(), scan.ranges.end(),
                                          [&scan](double range) { return is_valid_return(scan, range); });
  if (robot_moved && holds_a_return) {
    ++repeats_;
    frozen_ = frozen_ || repeats_ + 1 >= scans_to_freeze_;
  }
  return false;
}

}  // namespace vsnav::laser
