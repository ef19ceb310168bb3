#pragma once

#include <Eigen/Core>
#include <optional>

namespace vsnav::geometry {

/// Intrinsic parameters of a pinhole camera (THESIS §2): m = K (x, y, 1)ᵀ with
/// K = [[f_u, s, u_c], [0, f_v, v_c], [0, 0, 1]]. Pixel (0, 0) is the centre of the top-left pixel.
struct CameraIntrinsics {
  double fu = 0.0;    //!< [px] focal length along u (columns), > 0
  double fv = 0.0;    //!< [px] focal length along v (rows), > 0
  double uc = 0.0;    //!< [px] principal point, column
  double vc = 0.0;    //!< [px] principal point, row
  double skew = 0.0;  //!< [px] skew s of K (0 for square pixel grids)
};

/// A pinhole camera: intrinsics and image size. Points are in the optical frame (z forward, x right,
/// y down); normalized coordinates are (x, y) = (X/Z, Y/Z), metres at unit focal length.
class PinholeCamera {
 public:
  /// Throws InputError unless the focal lengths are > 0, every value is finite and the size is positive.
  PinholeCamera(const CameraIntrinsics& intrinsics, int width, int height);

  /// Square pixels, principal point at the image centre, horizontal field of view `hfov` [rad] ∈ (0, π).
  static PinholeCamera from_horizontal_fov(int width, int height, double hfov);

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  int width() const { return width_; }    //!< [px]
  int height() const { return height_; }  //!< [px]

  Eigen::Matrix3d K() const;
  Eigen::Matrix3d K_inverse() const;

  Eigen::Vector2d pixel_from_normalized(const Eigen::Vector2d& normalized) const;
  Eigen::Vector2d normalized_from_pixel(const Eigen::Vector2d& pixel) const;

  /// The pixel of a point in the optical frame, or nothing when it is not in front (Z ≤ 0).
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& cam_point) const;

  /// The ray through a pixel, at depth Z = 1.
  Eigen::Vector3d unproject(const Eigen::Vector2d& pixel) const;

  /// True when the pixel lies on the image: u ∈ [−½, width − ½), v ∈ [−½, height − ½), shrunk by
  /// `margin` [px] on every side.
  bool in_image(const Eigen::Vector2d& pixel, double margin = 0.0) const;

  /// True when the point is in front of the camera and projects into the image (shrunk by `margin` [px]).
  bool is_visible(const Eigen::Vector3d& cam_point, double margin = 0.0) const;

 private:
  CameraIntrinsics intrinsics_;
  int width_;
  int height_;
};

}  // namespace vsnav::geometry
