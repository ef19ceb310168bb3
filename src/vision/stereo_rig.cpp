#include "vsnav/vision/stereo_rig.hpp"

#include <cmath>
#include <string>

#include "vsnav/error.hpp"

namespace vsnav::vision {

StereoRig::StereoRig(const geometry::PinholeCamera& left, double baseline) : left_(left), baseline_(baseline) {
  if (!(baseline > 0.0) || !std::isfinite(baseline)) {
    throw InputError("StereoRig: the baseline must be a finite value > 0 m (got " + std::to_string(baseline) + ")");
  }
  if (left.intrinsics().skew != 0.0) {
    throw InputError("StereoRig: a rectified pair has no skew (got skew " + std::to_string(left.intrinsics().skew) +
                     " px)");
  }
}

std::optional<Eigen::Vector3d> StereoRig::triangulate(const Eigen::Vector2d& left_px,
                                                      const Eigen::Vector2d& right_px) const {
  const double disparity = left_px.x() - right_px.x();
  if (!(disparity > 0.0)) {
    return std::nullopt;
  }
  const geometry::CameraIntrinsics& k = left_.intrinsics();
  const double scale = baseline_ / disparity;  // [m/px] b/d, eq. B.36
  return Eigen::Vector3d(scale * (left_px.x() - k.uc), scale * (k.fu / k.fv) * (left_px.y() - k.vc), scale * k.fu);
}

std::optional<Eigen::Vector2d> StereoRig::project_left(const Eigen::Vector3d& left_point) const {
  return left_.project(left_point);
}

std::optional<Eigen::Vector2d> StereoRig::project_right(const Eigen::Vector3d& left_point) const {
  // The right optical centre is at (b, 0, 0) in the left frame, with the same orientation (eq. B.37–B.38).
  return left_.project(left_point - Eigen::Vector3d(baseline_, 0.0, 0.0));
}

double StereoRig::disparity_at(double depth) const { return left_.intrinsics().fu * baseline_ / depth; }

double StereoRig::depth_at(double disparity) const { return left_.intrinsics().fu * baseline_ / disparity; }

}  // namespace vsnav::vision
