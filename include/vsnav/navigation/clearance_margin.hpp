#pragma once

// A margin that holds: the robot slows down as its path closes on an obstacle and stops `min_clearance` short of it,
// as Nav2's collision monitor slows in its slow-down zone and the regulated pure pursuit regulates by proximity.
// With the robot's disk grown by the margin, a contact predicted t_c seconds ahead under the command (held) scales its
// linear speed by t_c / slowdown_time, so the speed falls with the distance left and is 0 at the margin. A robot
// already inside the margin (pushed there, or an obstacle that came to it) may only move so that its clearance does
// not shrink: away from the obstacle or along it.

#include <Eigen/Core>
#include <optional>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/laser/collision_prediction.hpp"
#include "vsnav/laser/point_groups.hpp"
#include "vsnav/navigation/sensor_frame.hpp"

namespace vsnav::navigation {

struct ClearanceMarginParams {
  double min_clearance = 0.10;  //!< [m] the gap kept between the robot's body and any obstacle point, ≥ 0
  double slowdown_time = 1.5;   //!< [s] the linear speed is scaled down from this long before the margin, > 0
  /// [rad/s] a command the margin slows to under half its speed may be turned by up to this much, to the turn rate
  /// that keeps the most speed: a path grazing the margin is steered along it rather than crept along, ≥ 0
  double steer_rate = 0.3;
};

/// `command` with its linear speed scaled for the margin to the points of `obstacles` (frame of `frame_T_robot`),
/// for a disk robot of `radius` [m]; `prediction` gives the control period and the contact tolerance. The angular
/// speed is kept.
Command keep_clearance_margin(const Command& command, const geometry::Pose2& frame_T_robot, double radius,
                              const laser::PointGroups& obstacles, const ClearanceMarginParams& params,
                              const laser::CollisionPredictionParams& prediction);

/// The point of `obstacles` nearest `robot` (their frame); nothing when there are none.
std::optional<Eigen::Vector2d> nearest_obstacle_point(const laser::PointGroups& obstacles,
                                                      const Eigen::Vector2d& robot);

/// [rad] The turn from the direction of travel `travel` [rad] to the nearer of the two directions along a point
/// that lies in the direction `to_point` from the robot (at right angles to it).
double turn_along_point(const Eigen::Vector2d& to_point, double travel);

/// [rad] For a robot inside the margin whose `command` would bring it closer to the nearest point of `obstacles`
/// (frame of `frame_T_robot`): the turn from its direction of travel to the nearer of the two directions along that
/// point (at right angles to it), which it can drive without closing in. `turning_round` (an avoidance turning the
/// robot round): to the other one when the command turns the other way, so that the robot is not turned back.
/// Nothing when the robot is outside the margin, the command has no linear speed, or nothing is near.
std::optional<double> turn_along_margin(const Command& command, const geometry::Pose2& frame_T_robot, double radius,
                                        const laser::PointGroups& obstacles, const ClearanceMarginParams& params,
                                        bool turning_round = false);

}  // namespace vsnav::navigation
