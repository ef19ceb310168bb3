#include "vsnav/control/interaction_matrix.hpp"

#include <cmath>

#include "vsnav/geometry/se3.hpp"
#include "vsnav/parameter_checks.hpp"

namespace vsnav::control {

namespace {

void require_positive_argument(double value, const char* what) {
  require_finite_argument(value, what);
  if (value <= 0.0) {
    throw InputError(std::string(what) + " must be > 0 (got " + format_number(value) + ")");
  }
}

double sinc(double x) { return std::abs(x) < 1e-8 ? 1.0 - x * x / 6.0 : std::sin(x) / x; }

}  // namespace

PointInteractionMatrix point_interaction_matrix(const Eigen::Vector2d& normalized, double depth) {
  require_positive_argument(depth, "point depth Z");
  const double x = normalized.x();
  const double y = normalized.y();
  const double inverse_depth = 1.0 / depth;
  PointInteractionMatrix L;
  L << -inverse_depth, 0.0, x * inverse_depth, x * y, -(1.0 + x * x), y,  //
      0.0, -inverse_depth, y * inverse_depth, 1.0 + y * y, -x * y, -x;
  return L;
}

PointInteractionMatrix spherical_interaction_matrix(const geometry::SphericalPoint& point, double distance) {
  require_positive_argument(distance, "point distance R");
  const double st = std::sin(point.theta);
  const double ct = std::cos(point.theta);
  const double sp = std::sin(point.phi);
  const double cp = std::cos(point.phi);
  if (std::abs(st) < 1e-9) {
    throw InputError("spherical point lies on the polar axis (sin(theta) = 0): its azimuth is undefined");
  }
  const double r = distance;
  PointInteractionMatrix L;
  L << -cp * ct / r, -sp * ct / r, st / r, sp, -cp, 0.0,  //
      sp / (r * st), -cp / (r * st), 0.0, cp * ct / st, sp * ct / st, -1.0;
  return L;
}

PlanarSphericalInteractionMatrix planar_spherical_interaction_matrix(const geometry::SphericalPoint& point,
                                                                     double distance) {
  const PointInteractionMatrix L = spherical_interaction_matrix(point, distance);
  PlanarSphericalInteractionMatrix planar;
  planar << L.col(0), L.col(1), L.col(5);
  return planar;
}

HybridInteractionMatrix hybrid_interaction_matrix(const Eigen::Vector2d& normalized, double desired_depth, double rho,
                                                  const Eigen::Vector3d& theta_u) {
  require_positive_argument(desired_depth, "desired depth Z*");
  require_positive_argument(rho, "depth ratio rho = Z/Z*");
  const double x = normalized.x();
  const double y = normalized.y();
  Eigen::Matrix3d L_v;
  L_v << 1.0, 0.0, -x, 0.0, 1.0, -y, 0.0, 0.0, 1.0;
  L_v *= -1.0 / (desired_depth * rho);
  Eigen::Matrix3d L_w;
  L_w << x * y, -(1.0 + x * x), y, 1.0 + y * y, -x * y, -x, -y, x, 0.0;
  const double theta = theta_u.norm();
  Eigen::Matrix3d L_theta_u = Eigen::Matrix3d::Identity();
  if (theta > 1e-12) {
    const Eigen::Matrix3d u_cross = geometry::skew(theta_u / theta);
    const double half_sinc = sinc(0.5 * theta);
    L_theta_u += 0.5 * theta * u_cross + (1.0 - sinc(theta) / (half_sinc * half_sinc)) * u_cross * u_cross;
  }
  HybridInteractionMatrix L = HybridInteractionMatrix::Zero();
  L.block<3, 3>(0, 0) = L_v;
  L.block<3, 3>(0, 3) = L_w;
  L.block<3, 3>(3, 3) = L_theta_u;
  return L;
}

}  // namespace vsnav::control
