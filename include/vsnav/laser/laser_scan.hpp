#pragma once

// One sweep of a 2-D laser range finder, with the meaning of ROS's sensor_msgs/LaserScan, and its returns
// as points (THESIS §4, eq. 2.1).

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "vsnav/geometry/pose2.hpp"

namespace vsnav::laser {

/// A scan as sensor_msgs/LaserScan defines it: beam i points at angle_min + i · angle_increment in the laser
/// frame (x forward, y left, angles counter-clockwise) and measured ranges[i].
struct LaserScan {
  double stamp = 0.0;            //!< [s] acquisition time of the first beam
  double angle_min = 0.0;        //!< [rad] direction of beam 0 in the laser frame
  double angle_increment = 0.0;  //!< [rad] angle between consecutive beams, > 0 (counter-clockwise sweep)
  double range_min = 0.0;        //!< [m] returns below this are invalid, ≥ 0
  double range_max = 0.0;        //!< [m] returns at or beyond this are invalid (no echo), > range_min
  std::vector<double> ranges;    //!< [m] one per beam; NaN, ±inf and out-of-range values mark invalid returns

  /// [rad] direction of beam i in the laser frame.
  double beam_angle(std::size_t beam) const { return angle_min + static_cast<double>(beam) * angle_increment; }
  /// [rad] direction of the last beam (sensor_msgs' angle_max); angle_min for an empty scan.
  double angle_max() const;
};

/// Throws InputError, naming the field, when the scan cannot be interpreted: no beams, a non-finite header
/// field, angle_increment ≤ 0, range_min < 0, range_max ≤ range_min, or a sweep wider than one turn.
/// Invalid *returns* are not errors: they are normal and dropped by valid_points().
void validate(const LaserScan& scan);

/// Whether a return is a measurement: finite, > 0, ≥ range_min and < range_max (THESIS §4 step 1).
bool is_valid_return(const LaserScan& scan, double range);

/// Whether the scan sees what is at `laser_point` [m] (laser frame): the point lies within the sweep and the beam
/// towards it does not return from more than `slack` [m] nearer (an occluder).
bool sees(const LaserScan& scan, const Eigen::Vector2d& laser_point, double slack);

/// Whether the scan saw through `laser_point` [m] (laser frame): the beam towards it, within the sweep, returned from
/// more than `margin` [m] beyond it, or from nowhere within range_max (the space it is in was free).
bool saw_through(const LaserScan& scan, const Eigen::Vector2d& laser_point, double margin);

/// A valid return of a scan.
struct ScanPoint {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  //!< [m] in the frame the points were asked in
  double range = 0.0;                                  //!< [m] measured range ρ
  double angle = 0.0;                                  //!< [rad] beam direction θ in the laser frame
};

/// Step 1 of THESIS §4: the valid returns of `scan` in beam order, at ρ (cos θ, sin θ) in the laser frame
/// (eq. 2.1) moved to frame F by `frame_T_laser` (identity: laser frame; the laser's mounting pose on the
/// robot: robot frame). Replaces the contents of `points`, reusing its capacity. Validates the scan.
void valid_points(const LaserScan& scan, const geometry::Pose2& frame_T_laser, std::vector<ScanPoint>& points);

/// The same, returned by value.
std::vector<ScanPoint> valid_points(const LaserScan& scan, const geometry::Pose2& frame_T_laser = {});

}  // namespace vsnav::laser
