#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "vsnav/geometry/pose2.hpp"

namespace vsnav::geometry {

/// Rotations by `angle` [rad] about the x, y and z axes (right-handed, counter-clockwise seen from the
/// tip of the axis).
Eigen::Matrix3d rotation_x(double angle);
Eigen::Matrix3d rotation_y(double angle);
Eigen::Matrix3d rotation_z(double angle);

/// Rotation by `angle` [rad] about `axis` (any non-zero length; throws InputError for a zero or
/// non-finite axis).
Eigen::Matrix3d rotation_about(const Eigen::Vector3d& axis, double angle);

/// θu of a rotation: the unit axis u times the angle θ ∈ [0, π] [rad] (the PBVS feature of THESIS §6).
/// Throws InputError when `rotation` is not a rotation matrix (to 1e-6).
Eigen::Vector3d theta_u(const Eigen::Matrix3d& rotation);

/// The rotation whose θu is `theta_u` (Rodrigues' formula).
Eigen::Matrix3d rotation_from_theta_u(const Eigen::Vector3d& theta_u);

/// The cross-product matrix: skew(a) b = a × b.
Eigen::Matrix3d skew(const Eigen::Vector3d& v);

/// The rigid motion x ↦ R x + t.
Eigen::Isometry3d make_isometry(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation);

/// Orientation of the camera optical frame (z forward, x right, y down) in the robot frame (REP-103:
/// x forward, y left, z up) for a level camera looking forward.
Eigen::Matrix3d robot_R_optical();

/// Pose of a forward-looking camera's optical frame in the robot frame: mounted `forward` [m] ahead of the
/// robot origin, `left` [m] to its left, `height` [m] above the floor, its optical axis pitched down by
/// `tilt_down` [rad] (0 for the level camera of THESIS §1).
Eigen::Isometry3d robot_T_cam(double forward, double left, double height, double tilt_down = 0.0);

/// A floor-plane pose as a 3-D motion (rotation about z, z = 0).
Eigen::Isometry3d to_isometry3(const Pose2& pose);

}  // namespace vsnav::geometry
