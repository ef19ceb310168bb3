#include "vsnav/geometry/pinhole_camera.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "input_checks.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::geometry {

PinholeCamera::PinholeCamera(const CameraIntrinsics& intrinsics, int width, int height)
    : intrinsics_(intrinsics), width_(width), height_(height) {
  const Eigen::Matrix<double, 5, 1> values(intrinsics.fu, intrinsics.fv, intrinsics.uc, intrinsics.vc,
                                           intrinsics.skew);
  detail::require_finite(values, "camera intrinsics (fu, fv, uc, vc, skew)");
  if (!(intrinsics.fu > 0.0) || !(intrinsics.fv > 0.0)) {
    throw InputError("camera focal lengths must be > 0 px (fu = " + std::to_string(intrinsics.fu) +
                     ", fv = " + std::to_string(intrinsics.fv) + ")");
  }
  if (width <= 0 || height <= 0) {
    throw InputError("camera image size must be positive (" + std::to_string(width) + " x " +
                     std::to_string(height) + " px)");
  }
}

PinholeCamera PinholeCamera::from_horizontal_fov(int width, int height, double hfov) {
  if (!(hfov > 0.0 && hfov < pi)) {
    throw InputError("horizontal field of view must be in (0, 180) degrees (got " +
                     std::to_string(rad_to_deg(hfov)) + ")");
  }
  const double f = 0.5 * width / std::tan(0.5 * hfov);
  return PinholeCamera({f, f, 0.5 * (width - 1), 0.5 * (height - 1), 0.0}, width, height);
}

Eigen::Matrix3d PinholeCamera::K() const {
  Eigen::Matrix3d k;
  k << intrinsics_.fu, intrinsics_.skew, intrinsics_.uc,
       0.0, intrinsics_.fv, intrinsics_.vc,
       0.0, 0.0, 1.0;
  return k;
}

Eigen::Matrix3d PinholeCamera::K_inverse() const {
  // Closed form of the upper-triangular inverse.
  const auto& [fu, fv, uc, vc, s] = intrinsics_;
  Eigen::Matrix3d k;
  k << 1.0 / fu, -s / (fu * fv), (s * vc - fv * uc) / (fu * fv),
       0.0, 1.0 / fv, -vc / fv,
       0.0, 0.0, 1.0;
  return k;
}

Eigen::Vector2d PinholeCamera::pixel_from_normalized(const Eigen::Vector2d& normalized) const {
  return {intrinsics_.fu * normalized.x() + intrinsics_.skew * normalized.y() + intrinsics_.uc,
          intrinsics_.fv * normalized.y() + intrinsics_.vc};
}

Eigen::Vector2d PinholeCamera::normalized_from_pixel(const Eigen::Vector2d& pixel) const {
  const double y = (pixel.y() - intrinsics_.vc) / intrinsics_.fv;
  const double x = (pixel.x() - intrinsics_.uc - intrinsics_.skew * y) / intrinsics_.fu;
  return {x, y};
}

std::optional<Eigen::Vector2d> PinholeCamera::project(const Eigen::Vector3d& cam_point) const {
  if (!(cam_point.z() > 0.0)) {
    return std::nullopt;
  }
  return pixel_from_normalized(cam_point.head<2>() / cam_point.z());
}

Eigen::Vector3d PinholeCamera::unproject(const Eigen::Vector2d& pixel) const {
  return normalized_from_pixel(pixel).homogeneous();
}

bool PinholeCamera::in_image(const Eigen::Vector2d& pixel, double margin) const {
  return pixel.x() >= -0.5 + margin && pixel.x() < width_ - 0.5 - margin && pixel.y() >= -0.5 + margin &&
         pixel.y() < height_ - 0.5 - margin;
}

bool PinholeCamera::is_visible(const Eigen::Vector3d& cam_point, double margin) const {
  const auto pixel = project(cam_point);
  return pixel && in_image(*pixel, margin);
}

}  // namespace vsnav::geometry
