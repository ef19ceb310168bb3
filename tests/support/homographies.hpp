#pragma once

// Homographies that the vision tests build their views and image motions from.

#include <Eigen/Core>

namespace vsnav::testutil {

/// The homography of an image shift by (dx, dy) [px].
inline Eigen::Matrix3d translation_homography(double dx, double dy) {
  Eigen::Matrix3d T = Eigen::Matrix3d::Identity();
  T(0, 2) = dx;
  T(1, 2) = dy;
  return T;
}

}  // namespace vsnav::testutil
