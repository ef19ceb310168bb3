#pragma once

// Private to the vision module: the warp of ESM (THESIS §3, as ViSP's vpTemplateTrackerWarpHomographySL3), apart
// from its cost (esm_ssd_cost.hpp). A homography of SL(3) is updated by the exponential of an increment x ∈ sl(3),
// H ← H exp(A(x)); A's eight generators are translations, rotation and shear, scalings and the projective terms.

#include <Eigen/Core>
#include <unsupported/Eigen/MatrixFunctions>

namespace vsnav::vision::detail {

using Sl3Increment = Eigen::Matrix<double, 8, 1>;

/// A(x): the sl(3) matrix of the increment x (trace 0).
inline Eigen::Matrix3d sl3_matrix(const Sl3Increment& x) {
  Eigen::Matrix3d A;
  A << x(4), x(2), x(0), x(3), -x(4) - x(5), x(1), x(6), x(7), x(5);
  return A;
}

/// H exp(A(x)).
inline Eigen::Matrix3d sl3_update(const Eigen::Matrix3d& H, const Sl3Increment& x) { return H * sl3_matrix(x).exp(); }

/// The warp's eight columns of the Jacobian: the gradient (gx, gy) at each sample (u, v), normalized template
/// coordinates, times ∂π(exp(A(x)) p)/∂x at x = 0, one column per generator of sl3_matrix.
template <typename Jacobian, typename Gradient, typename Coordinate>
void write_sl3_jacobian(Jacobian&& J, const Gradient& gx, const Gradient& gy, const Coordinate& u, const Coordinate& v) {
  J.col(0).array() = gx;
  J.col(1).array() = gy;
  J.col(2).array() = gx * v;
  J.col(3).array() = gy * u;
  J.col(4).array() = gx * u - gy * v;
  J.col(5).array() = -gx * u - 2.0f * gy * v;
  J.col(6).array() = -u * (gx * u + gy * v);
  J.col(7).array() = -v * (gx * u + gy * v);
}

}  // namespace vsnav::vision::detail
