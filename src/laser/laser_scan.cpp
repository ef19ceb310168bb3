#include "vsnav/laser/laser_scan.hpp"

#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::laser {

namespace {

void require_finite(double value, const char* field) {
  if (!std::isfinite(value)) {
    throw InputError(std::string("laser scan: ") + field + " must be finite (got " + std::to_string(value) + ")");
  }
}

// The beam of `scan` pointing towards `laser_point`, or nothing in the blind sector of a sweep short of a turn.
std::optional<std::size_t> beam_towards(const LaserScan& scan, const Eigen::Vector2d& laser_point) {
  if (scan.ranges.empty() || !(scan.angle_increment > 0.0)) {
    return std::nullopt;
  }
  const double turn = 2.0 * std::numbers::pi;
  const double past_first = std::fmod(std::atan2(laser_point.y(), laser_point.x()) - scan.angle_min, turn);
  const double beam = std::round((past_first < 0.0 ? past_first + turn : past_first) / scan.angle_increment);
  const double beams = static_cast<double>(scan.ranges.size());
  if (beam < beams) {
    return static_cast<std::size_t>(beam);
  }
  if (beams * scan.angle_increment < turn - scan.angle_increment) {
    return std::nullopt;
  }
  return 0;  // a full turn: round to its first beam
}

}  // namespace

double LaserScan::angle_max() const {
  return ranges.empty() ? angle_min : beam_angle(ranges.size() - 1);
}

void validate(const LaserScan& scan) {
  require_finite(scan.stamp, "stamp");
  require_finite(scan.angle_min, "angle_min");
  require_finite(scan.angle_increment, "angle_increment");
  require_finite(scan.range_min, "range_min");
  require_finite(scan.range_max, "range_max");
  if (scan.ranges.empty()) {
    throw InputError("laser scan: ranges is empty (a scan needs at least one beam)");
  }
  if (scan.angle_increment <= 0.0) {
    throw InputError("laser scan: angle_increment must be > 0 rad, beams sweeping counter-clockwise (got " +
                     std::to_string(scan.angle_increment) +
                     "); reverse the ranges and negate the increment of a clockwise scanner");
  }
  if (scan.range_min < 0.0) {
    throw InputError("laser scan: range_min must be ≥ 0 m (got " + std::to_string(scan.range_min) + ")");
  }
  if (scan.range_max <= scan.range_min) {
    throw InputError("laser scan: range_max (" + std::to_string(scan.range_max) + " m) must exceed range_min (" +
                     std::to_string(scan.range_min) + " m)");
  }
  const double sweep = scan.angle_increment * static_cast<double>(scan.ranges.size() - 1);
  if (sweep >= 2.0 * geometry::pi) {
    throw InputError("laser scan: " + std::to_string(scan.ranges.size()) + " beams of " +
                     std::to_string(scan.angle_increment) + " rad sweep " + std::to_string(sweep) +
                     " rad, more than one turn; check angle_increment");
  }
}

bool is_valid_return(const LaserScan& scan, double range) {
  return std::isfinite(range) && range > 0.0 && range >= scan.range_min && range < scan.range_max;
}

bool sees(const LaserScan& scan, const Eigen::Vector2d& laser_point, double slack) {
  const std::optional<std::size_t> beam = beam_towards(scan, laser_point);
  if (!beam) {
    return false;
  }
  const double range = scan.ranges[*beam];
  return !(is_valid_return(scan, range) && range < laser_point.norm() - slack);
}

bool saw_through(const LaserScan& scan, const Eigen::Vector2d& laser_point, double margin) {
  const std::optional<std::size_t> beam = beam_towards(scan, laser_point);
  const double distance = laser_point.norm();
  if (!beam || !(distance < scan.range_max)) {
    return false;
  }
  const double range = scan.ranges[*beam];
  const bool no_echo = range >= scan.range_max && !std::isnan(range);  // +inf or beyond: nothing there
  return no_echo || (is_valid_return(scan, range) && range > distance + margin);
}

void valid_points(const LaserScan& scan, const geometry::Pose2& frame_T_laser, std::vector<ScanPoint>& points) {
  validate(scan);
  points.clear();
  const Eigen::Matrix2d rotation = frame_T_laser.rotation();
  const Eigen::Vector2d translation = frame_T_laser.translation();
  for (std::size_t beam = 0; beam < scan.ranges.size(); ++beam) {
    const double range = scan.ranges[beam];
    if (!is_valid_return(scan, range)) {
      continue;
    }
    const double angle = scan.beam_angle(beam);
    const Eigen::Vector2d laser_point(range * std::cos(angle), range * std::sin(angle));  // eq. 2.1
    points.push_back({rotation * laser_point + translation, range, angle});
  }
}

std::vector<ScanPoint> valid_points(const LaserScan& scan, const geometry::Pose2& frame_T_laser) {
  std::vector<ScanPoint> points;
  valid_points(scan, frame_T_laser, points);
  return points;
}

}  // namespace vsnav::laser
