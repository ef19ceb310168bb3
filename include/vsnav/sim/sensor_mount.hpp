#pragma once

#include "vsnav/geometry/pose2.hpp"

namespace vsnav::sim {

/// Where a sensor sits on the robot (REP-103 robot frame: x forward, y left, z up). Every simulated sensor
/// looks straight ahead, level: the thesis robot's camera and laser do.
struct SensorMount {
  double x = 0.0;  //!< [m] ahead of the robot origin (the wheel axis centre)
  double y = 0.0;  //!< [m] to its left
  double z = 0.0;  //!< [m] above the floor

  /// The sensor's pose on the floor plane, `robot_T_sensor`.
  geometry::Pose2 robot_T_sensor() const { return {x, y, 0.0}; }
};

}  // namespace vsnav::sim
