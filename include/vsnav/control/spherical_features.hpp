#pragma once

// The visual features of spherical IBVS (THESIS §8, Appendix C): the target points as bearings on the camera's
// unit sphere, their spherical coordinates (θ, φ) in one of the sphere frames, the error to the reference and
// the stacked interaction matrix. A bearing represents any direction, behind the camera or in its image plane
// included, where a perspective image point would be ambiguous or infinite.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "vsnav/control/servo_law.hpp"
#include "vsnav/geometry/spherical_camera.hpp"

namespace vsnav::control {

/// What the spherical laws see at one tick, everything in the camera's optical frame (z forward, x right,
/// y down); the sphere frame the features are measured in is the law's choice.
struct SphericalServoInput {
  std::vector<Eigen::Vector3d> current_bearings;  //!< unit vectors from the current camera centre to the points
  std::vector<Eigen::Vector3d> desired_bearings;  //!< the same points from the desired (reference) camera
  std::vector<double> current_distances;          //!< [m] R of each point from the current camera centre, > 0
  std::vector<double> desired_distances;          //!< [m] R* of each point from the desired camera centre, > 0
  /// Pose of the current camera in the desired camera frame [m] (the laws that need it: symmetric virtual
  /// features, the switching scheme).
  Eigen::Isometry3d desired_T_current = Eigen::Isometry3d::Identity();
};

/// The perspective input on the sphere: bearings (x, y, 1)/‖(x, y, 1)‖ and distances R = Z‖(x, y, 1)‖. Needs
/// the current depths, and takes the desired ones when given (else desired_distances stays empty); throws
/// InputError for missing or non-positive ones.
SphericalServoInput spherical_input(const ServoInput& input);

/// The stacked features of every point, in `frame`: e = (θ₁ − θ₁*, φ₁ − φ₁*, …) with the azimuth differences
/// wrapped to [−π, π], and L = [L₁; L₂; …] (spherical_interaction_matrix at the current points) for the twist
/// expressed in the sphere frame.
struct SphericalFeatureError {
  std::vector<geometry::SphericalPoint> current;  //!< (θ, φ) of each current point
  std::vector<geometry::SphericalPoint> desired;  //!< (θ*, φ*) of each desired point
  Eigen::VectorXd error;                          //!< [rad] 2n
  Eigen::MatrixXd interaction;                    //!< 2n × 6
};

/// Throws InputError when the counts differ, for fewer than `minimum_points` points, a non-positive distance,
/// a zero bearing or a point on the frame's polar axis (its azimuth is undefined).
SphericalFeatureError spherical_feature_error(const SphericalServoInput& input, geometry::SphereFrame frame,
                                              std::size_t minimum_points = 1);

/// The sphere frame's pose on the robot: at the camera's centre, with the axes of `frame` (the modified frame
/// of a level camera has the robot's axes). robot_camera_jacobian of it gives J in sphere coordinates
/// (eq. 3.38 for the modified frame).
Eigen::Isometry3d robot_T_sphere(const Eigen::Isometry3d& robot_T_cam, geometry::SphereFrame frame);

/// The rotation taking sphere-frame coordinates to optical ones (a twist in the sphere frame moves the camera
/// by cam_R_sphere υ, cam_R_sphere ω).
Eigen::Matrix3d cam_R_sphere(geometry::SphereFrame frame);

}  // namespace vsnav::control
