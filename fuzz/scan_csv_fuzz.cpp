// The CSV scan reader (laser/scan_file.hpp) on arbitrary text: it returns scans or throws InputError, and
// what it returns survives a round trip through write_scan_csv bit for bit (NaN as NaN).

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <vector>

#include "fuzz_support.hpp"
#include "vsnav/error.hpp"
#include "vsnav/laser/scan_file.hpp"

namespace {

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0; }

bool same(const vsnav::laser::LaserScan& a, const vsnav::laser::LaserScan& b) {
  if (!same(a.stamp, b.stamp) || !same(a.angle_min, b.angle_min) || !same(a.angle_increment, b.angle_increment) ||
      !same(a.range_min, b.range_min) || !same(a.range_max, b.range_max) || a.ranges.size() != b.ranges.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.ranges.size(); ++i) {
    if (!same(a.ranges[i], b.ranges[i])) {
      return false;
    }
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<vsnav::laser::LaserScan> scans;
  try {
    scans = vsnav::laser::parse_scan_csv(vsnav::fuzz::as_text(data, size), "fuzz.csv");
  } catch (const vsnav::InputError&) {
    return 0;
  }
  std::ostringstream written;
  vsnav::laser::write_scan_csv(written, scans);
  const auto again = vsnav::laser::parse_scan_csv(written.str(), "written.csv");
  if (again.size() != scans.size()) {
    std::abort();
  }
  for (std::size_t i = 0; i < scans.size(); ++i) {
    if (!same(scans[i], again[i])) {
      std::abort();
    }
  }
  return 0;
}
