#pragma once

// Interaction matrices of the visual features of THESIS §6 and §8: how each feature moves when the camera
// moves with the twist v = (υ, ω) expressed in the camera frame (control/robot_camera_jacobian.hpp), ṡ = L v.

#include <Eigen/Core>

#include "vsnav/geometry/spherical_camera.hpp"

namespace vsnav::control {

using PointInteractionMatrix = Eigen::Matrix<double, 2, 6>;
using HybridInteractionMatrix = Eigen::Matrix<double, 6, 6>;
/// Rows (θ, φ), columns (υ_x, υ_y, ω_z): the planar-motion part of the spherical matrix (eq. 3.37).
using PlanarSphericalInteractionMatrix = Eigen::Matrix<double, 2, 3>;

/// L_p of the normalized image point (x, y) at depth Z [m] > 0 in the optical frame:
/// [[−1/Z, 0, x/Z, xy, −(1+x²), y], [0, −1/Z, y/Z, 1+y², −xy, −x]]. Throws InputError for Z ≤ 0.
PointInteractionMatrix point_interaction_matrix(const Eigen::Vector2d& normalized, double depth);

/// L of the spherical coordinates (θ, φ) of a point at distance R [m] > 0 from the centre (THESIS §8,
/// the form checked there by finite differences), for the twist expressed in the same frame as the
/// sphere coordinates: L_θ = [−cφcθ/R, −sφcθ/R, sθ/R, sφ, −cφ, 0], L_φ = [sφ/(R sθ), −cφ/(R sθ), 0,
/// cφcθ/sθ, sφcθ/sθ, −1]. Throws InputError for R ≤ 0 or a point on the polar axis (sin θ < 1e-9).
PointInteractionMatrix spherical_interaction_matrix(const geometry::SphericalPoint& point, double distance);

/// Eq. 3.37: the columns (υ_x, υ_y, ω_z) of spherical_interaction_matrix, the only ones a camera moving in its
/// sphere frame's x-y plane and turning about its z axis excites (the modified frame of a level camera on the
/// robot: x forward, y left, z up): [[−cφcθ/R, −sφcθ/R, 0], [sφ/(R sθ), −cφ/(R sθ), −1]]. Same errors as
/// spherical_interaction_matrix.
PlanarSphericalInteractionMatrix planar_spherical_interaction_matrix(const geometry::SphericalPoint& point,
                                                                     double distance);

/// L of the 2½-D features s = (x, y, log(Z/Z*), θu) (THESIS §6): [[L_υ, L_ω], [0, L_θu]] with
/// L_υ = −1/(Z*ρ) [[1, 0, −x], [0, 1, −y], [0, 0, 1]], ρ = Z/Z*, L_ω = [[xy, −(1+x²), y], [1+y², −xy, −x],
/// [−y, x, 0]], and L_θu = I + (θ/2)[u]× + (1 − sinc θ / sinc²(θ/2))[u]×² for θu of desired_R_current (the
/// rotation of the current camera frame in the desired one) and ω in the current frame (the sign of the
/// [u]× term is that of this convention, pinned by a finite-difference test). (x, y) is the normalized image of the
/// reference point at depth Z = ρ Z*. Throws InputError for Z*, ρ ≤ 0.
HybridInteractionMatrix hybrid_interaction_matrix(const Eigen::Vector2d& normalized, double desired_depth, double rho,
                                                  const Eigen::Vector3d& theta_u);

}  // namespace vsnav::control
