#pragma once

#include <Eigen/Core>

namespace vsnav::geometry {

/// Which axes the unit sphere's coordinates are measured in (THESIS §8).
enum class SphereFrame {
  conventional,  //!< the optical frame: z = optical axis, x right, y down
  modified,      //!< the thesis's frame for planar motion: x = optical axis, y left, z up
};

/// Spherical coordinates of a point on the unit sphere, in one of the SphereFrames.
struct SphericalPoint {
  double theta = 0.0;  //!< [rad] polar angle from the frame's z axis, ∈ [0, π]
  double phi = 0.0;    //!< [rad] azimuth from the frame's x axis towards its y axis, ∈ [−π, π]
};

/// The unit-sphere camera model of THESIS §8: a 3-D point P maps to p_s = P/‖P‖. Unlike the perspective
/// image it represents points behind the camera and near the image plane.
class SphericalCamera {
 public:
  explicit SphericalCamera(SphereFrame frame = SphereFrame::conventional) : frame_(frame) {}

  SphereFrame frame() const { return frame_; }

  /// p_s of a point given in the optical frame, expressed in this camera's sphere frame. Throws
  /// InputError for the camera centre itself or a non-finite point.
  Eigen::Vector3d project(const Eigen::Vector3d& cam_point) const;

  /// p_s of the normalized image point (x, y): (x, y, 1)/√(x² + y² + 1) in this camera's sphere frame.
  Eigen::Vector3d project_normalized(const Eigen::Vector2d& normalized) const;

  /// (θ, φ) of a sphere point given in this camera's sphere frame: θ = atan2(√(x² + y²), z),
  /// φ = atan2(y, x). Any non-zero vector is accepted (it is the direction that counts).
  SphericalPoint coordinates(const Eigen::Vector3d& sphere_point) const;

  /// The unit vector, in this camera's sphere frame, with spherical coordinates (θ, φ).
  Eigen::Vector3d sphere_point(const SphericalPoint& coordinates) const;

  /// A direction of this camera's sphere frame expressed in the optical frame, and back.
  Eigen::Vector3d optical_from_sphere(const Eigen::Vector3d& sphere_vector) const;
  Eigen::Vector3d sphere_from_optical(const Eigen::Vector3d& optical_vector) const;

 private:
  SphereFrame frame_;
};

}  // namespace vsnav::geometry
