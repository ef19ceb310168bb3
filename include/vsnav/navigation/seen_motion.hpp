#pragma once

// Whether a motion keeps the robot's body in space the laser has seen (laser::SeenSpace): the leading half of the
// disk footprint, in the direction of travel, at the poses the motion reaches. Turning in place sweeps nothing new
// with a disk footprint; backing up, in the laser's blind sector, is what this refuses.

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/geometry/unicycle_velocity.hpp"
#include "vsnav/laser/seen_space.hpp"

namespace vsnav::navigation {

/// Whether the leading edge of the robot's disk of `radius` [m] at `odom_T_robot` lies outside seen space, in the
/// direction of `linear` [m/s] (5 points over ±60° of it); false at rest.
bool leading_edge_unseen(double linear, double radius, const geometry::Pose2& odom_T_robot,
                         const laser::SeenSpace& seen);

/// Whether holding `command` for `horizon` [s] from `odom_T_robot` moves the leading edge of the disk outside seen
/// space: it is outside now, or at any of the poses every `step` [s] (points inside the footprint now are the
/// robot's own place).
bool sweeps_unseen_space(const geometry::UnicycleVelocity& command, double radius, const geometry::Pose2& odom_T_robot,
                         const laser::SeenSpace& seen, double horizon, double step = 0.1);

}  // namespace vsnav::navigation
