// The YAML scan reader (laser/scan_file.hpp: sensor_msgs/LaserScan as `rostopic echo` prints it) on arbitrary
// text: scans, each valid, or InputError; and the valid returns of every scan it accepts.

#include <vector>

#include "fuzz_support.hpp"
#include "vsnav/error.hpp"
#include "vsnav/laser/scan_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<vsnav::laser::LaserScan> scans;
  try {
    scans = vsnav::laser::parse_scan_yaml(vsnav::fuzz::as_text(data, size), "fuzz.yaml");
  } catch (const vsnav::InputError&) {
    return 0;
  }
  for (const auto& scan : scans) {
    vsnav::laser::validate(scan);  // what the reader returns is a scan the pipeline accepts
    (void)vsnav::laser::valid_points(scan);
  }
  return 0;
}
