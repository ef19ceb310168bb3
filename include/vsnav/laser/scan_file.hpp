#pragma once

// Laser scans in files users can make from their own logs (a rosbag echoed to YAML, a CSV export).
//
// CSV: one scan per line, `stamp, angle_min, angle_increment, range_min, range_max, range_0, …, range_{n−1}`
// (seconds, radians, metres). Ranges may be `nan`, `inf`, `-inf` (invalid returns). Blank lines and lines
// starting with `#` are skipped.
//
// YAML: the sensor_msgs/LaserScan field names, one scan per document, a list of scans, or documents
// separated by `---` as `rostopic echo` prints them. Required: angle_min, angle_increment, range_min,
// range_max, ranges. The time is `stamp` [s], or header.stamp as {secs, nsecs} (ROS 1) or {sec, nanosec}
// (ROS 2); 0 when absent. angle_max, when present, must agree with the last beam's angle. header.seq,
// header.frame_id, time_increment, scan_time and intensities are accepted and ignored; any other key is an
// error (it is most likely a misspelt field). Ranges may be `.nan`, `.inf`, `nan`, `inf`.

#include <filesystem>
#include <iosfwd>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "vsnav/laser/laser_scan.hpp"

namespace vsnav::laser {

/// The scans of a CSV text. `source` names the text in messages (a file name). Throws InputError naming the
/// source, the line and the field for a malformed or truncated line; each scan is also validate()d.
std::vector<LaserScan> parse_scan_csv(std::string_view text, std::string_view source = "CSV text");

/// The scans of a YAML text (see above). Throws InputError naming the source, the line and the field.
std::vector<LaserScan> parse_scan_yaml(std::string_view text, std::string_view source = "YAML text");

/// The scans of a `.csv`, `.yaml` or `.yml` file (chosen by extension). Throws InputError when the file
/// cannot be read, has another extension, or holds no scan.
std::vector<LaserScan> read_scan_file(const std::filesystem::path& path);

/// Writes scans in the CSV format above (17 significant digits: a round trip is exact).
void write_scan_csv(std::ostream& out, std::span<const LaserScan> scans);

}  // namespace vsnav::laser
