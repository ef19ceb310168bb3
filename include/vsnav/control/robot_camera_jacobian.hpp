#pragma once

// How the robot's two inputs move a camera it carries (THESIS §6, and §8 for the sphere's axes).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vsnav::control {

/// A twist (υ_x, υ_y, υ_z, ω_x, ω_y, ω_z): linear [m/s] then angular [rad/s] velocity of a frame,
/// both expressed in that frame (a point P fixed in the world moves in it as Ṗ = −υ − ω × P).
using Twist = Eigen::Matrix<double, 6, 1>;

/// J with v_frame = J (υ, ω)ᵀ: columns J_υ and J_ω.
using RobotCameraJacobian = Eigen::Matrix<double, 6, 2>;

/// J for a frame rigidly mounted on the robot at `robot_T_frame` (any position, orientation and tilt):
/// the robot twist (υ, 0, 0, 0, 0, ω) moved to the frame, v_frame = frame_R_robot (υ e_x + ω e_z × p,
/// ω e_z) with p the frame's origin in the robot frame. For the level optical frame at (t_x, t_y)
/// (robot_T_cam(t_x, t_y, h)) this is THESIS §6's J_υ = (0, 0, 1, 0, 0, 0), J_ω = (−t_x, 0, −t_y, 0, −1, 0);
/// for the sphere frame of §8 (x forward, y left, z up: the robot's axes) it is eq. 3.38's
/// J_υ = (1, 0, 0, 0, 0, 0), J_ω = (−t_y, t_x, 0, 0, 0, 1).
RobotCameraJacobian robot_camera_jacobian(const Eigen::Isometry3d& robot_T_frame);

}  // namespace vsnav::control
