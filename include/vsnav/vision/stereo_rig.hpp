#pragma once

// A rectified stereo pair (THESIS Appendix B.6, Fig. B.4): two identical pinhole cameras with parallel optical
// axes, the right one `baseline` to the right of the left one (along the left optical frame's x axis), so that
// a point appears on the same row in both images and its disparity d = u_l − u_r > 0 gives its depth.
// Everything is expressed in the left camera's optical frame (x right, y down, z forward).

#include <Eigen/Core>
#include <optional>

#include "vsnav/geometry/pinhole_camera.hpp"

namespace vsnav::vision {

class StereoRig {
 public:
  /// Throws InputError unless `baseline` [m] is finite and > 0 and the camera has no skew (a rectified pair).
  StereoRig(const geometry::PinholeCamera& left, double baseline);

  const geometry::PinholeCamera& left() const { return left_; }
  double baseline() const { return baseline_; }  //!< [m]

  /// The 3-D point in the left optical frame seen at `left_px` and `right_px` (eq. B.36):
  /// (X, Y, Z) = (b(u_l − c_u)/d, b (f_u/f_v)(v_l − c_v)/d, f_u b/d), d = u_l − u_r (the thesis's form for
  /// f_u = f_v). The row of the right point is not used: in a rectified pair it is the left one's. Nothing
  /// when d ≤ 0 (a point at or beyond infinity).
  std::optional<Eigen::Vector3d> triangulate(const Eigen::Vector2d& left_px, const Eigen::Vector2d& right_px) const;

  /// Pixel of a left-frame point in the left image (eq. B.37 with d = 0); nothing when Z ≤ 0.
  std::optional<Eigen::Vector2d> project_left(const Eigen::Vector3d& left_point) const;
  /// Pixel of a left-frame point in the right image (eq. B.37 with the baseline shift); nothing when Z ≤ 0.
  std::optional<Eigen::Vector2d> project_right(const Eigen::Vector3d& left_point) const;

  /// [px] disparity f_u b / Z of a point at depth `depth` [m] > 0.
  double disparity_at(double depth) const;
  /// [m] depth f_u b / d of a disparity `disparity` [px] > 0.
  double depth_at(double disparity) const;

 private:
  geometry::PinholeCamera left_;
  double baseline_;
};

}  // namespace vsnav::vision
