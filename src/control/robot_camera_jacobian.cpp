#include "vsnav/control/robot_camera_jacobian.hpp"

namespace vsnav::control {

RobotCameraJacobian robot_camera_jacobian(const Eigen::Isometry3d& robot_T_frame) {
  const Eigen::Matrix3d frame_R_robot = robot_T_frame.linear().transpose();
  const Eigen::Vector3d origin = robot_T_frame.translation();
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  RobotCameraJacobian jacobian;
  jacobian.col(0) << frame_R_robot * Eigen::Vector3d::UnitX(), Eigen::Vector3d::Zero();
  // A rotation ω about the robot's vertical axis moves the frame's origin by ω e_z × p.
  jacobian.col(1) << frame_R_robot * up.cross(origin), frame_R_robot * up;
  return jacobian;
}

}  // namespace vsnav::control
