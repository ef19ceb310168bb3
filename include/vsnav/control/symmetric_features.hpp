#pragma once

// Symmetric virtual features (THESIS §8, §3.6.3.2): spherical IBVS behaves best when the points sit
// symmetrically about the optical axis at the desired pose (no coupling into the motions the robot cannot
// make); any planar target can be given such points virtually. Four points of the target plane whose
// reference images are the corners of a square centred on the optical axis are warped into the current view
// through the plane's homography.

#include "vsnav/control/spherical_features.hpp"

namespace vsnav::control {

/// The four virtual points that replace the input's points: their reference images are the normalized points
/// (a, a), (−a, a), (−a, −a), (a, −a) with a half the mean of the width and height of the desired points'
/// image, i.e. a square of the target's size centred on the desired optical axis, lifted onto the target plane
/// nᵀX* = d fitted to the desired points (X* = R* b*), and taken into the current camera frame by the
/// homography cur_H_ref = R + t nᵀ/d of input.desired_T_current (THESIS §2): X = cur_H_ref X*, which for a
/// point of the plane is its current position (bearing X/‖X‖, distance ‖X‖, behind the camera included).
/// Needs at least 3 desired points in front of the desired camera, with distances, not collinear; throws
/// InputError otherwise or when the plane is seen edge-on from the desired camera.
SphericalServoInput symmetric_virtual_input(const SphericalServoInput& input);

/// The virtual points with the point of the target plane on the desired optical axis (the centre of their
/// square; the centroid of the four for a target facing the desired camera), both in the current view.
struct SymmetricVirtualTarget {
  SphericalServoInput points;      //!< symmetric_virtual_input
  Eigen::Vector3d current_centre;  //!< [m] the plane's point on the desired optical axis, current optical frame
};

/// symmetric_virtual_input with the centre; same requirements and errors.
SymmetricVirtualTarget symmetric_virtual_target(const SphericalServoInput& input);

}  // namespace vsnav::control
