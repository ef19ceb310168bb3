#pragma once

// Private to the experiments module: how the servo simulations (servo_simulation.cpp, spherical_simulation.cpp)
// end each tick and each run. The robot is a unicycle under a zero-order hold: the law's command, within the
// base's limits, applied for one sample time; the goal is the origin of the goal frame.

#include <cmath>
#include <vector>

#include "vsnav/control/unicycle.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/unicycle_velocity.hpp"

namespace vsnav::experiments::detail {

/// Records `sample` with `wanted` limited from `previous` (which it updates) and returns the pose after one period
/// of that command. `Sample` has `pose` (goal_T_robot) and `command`.
template <typename Sample>
geometry::Pose2 drive_one_period(Sample sample, const geometry::UnicycleVelocity& wanted,
                                 geometry::UnicycleVelocity& previous, const control::VelocityLimits& limits,
                                 double period, std::vector<Sample>& samples) {
  sample.command = control::limit_command(wanted, previous, limits, period);
  previous = sample.command;
  samples.push_back(sample);
  return geometry::integrate_unicycle(samples.back().pose, samples.back().command, period);
}

/// The run's final position [m] and heading [deg] errors and duration [s], from its last sample.
template <typename Run>
void record_final_errors(Run& run) {
  const geometry::Pose2& final_pose = run.samples.back().pose;
  run.final_position_error_m = std::hypot(final_pose.x, final_pose.y);
  run.final_heading_error_deg = std::abs(geometry::rad_to_deg(geometry::wrap_angle(final_pose.theta)));
  run.duration_s = run.samples.back().t;
}

}  // namespace vsnav::experiments::detail
