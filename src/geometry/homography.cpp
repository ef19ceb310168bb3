#include "vsnav/geometry/homography.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "input_checks.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::geometry {

namespace {

constexpr double kUnitTolerance = 1e-6;
constexpr double kSingularRatio = 1e-12;  // σ₃/σ₁ below which H is treated as singular
constexpr double kPlanarFormTolerance = 1e-6;

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

bool same_solution(const HomographyDecomposition& a, const HomographyDecomposition& b) {
  constexpr double tolerance = 1e-9;
  return (a.R - b.R).norm() < tolerance && (a.t_over_d - b.t_over_d).norm() < tolerance &&
         (a.n - b.n).norm() < tolerance;
}

// All four solutions of H = R + (t/d) nᵀ for a normalized H (σ₂ = 1, det > 0), before visibility.
std::vector<HomographyDecomposition> decompose_normalized(const Eigen::Matrix3d& H) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d sigma = svd.singularValues();
  const double s1sq = sigma(0) * sigma(0);
  const double s2sq = sigma(1) * sigma(1);
  const double s3sq = sigma(2) * sigma(2);
  const double gap = s1sq - s3sq;
  if (gap < 1e-12) {
    // σ₁ = σ₂ = σ₃: H is a rotation, t = 0 and n is unobservable.
    return {{svd.matrixU() * svd.matrixV().transpose(), Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()}};
  }
  const Eigen::Matrix3d& V = svd.matrixV();
  const Eigen::Vector3d v1 = V.col(0);
  const Eigen::Vector3d v2 = V.col(1);
  const Eigen::Vector3d v3 = V.col(2);
  // u₊, u₋: the unit vectors orthogonal to v₂ whose length H preserves. H keeps every vector of the plane
  // spanned by v₂ and u, so that plane is parallel to the scene plane: n = v₂ × u.
  const double a = std::sqrt(std::max(0.0, s2sq - s3sq));
  const double b = std::sqrt(std::max(0.0, s1sq - s2sq));
  const double c = std::sqrt(gap);
  const Eigen::Vector3d Hv2 = H * v2;

  std::vector<HomographyDecomposition> solutions;
  for (const double side : {1.0, -1.0}) {
    const Eigen::Vector3d u = (a * v1 + side * b * v3) / c;
    const Eigen::Vector3d Hu = H * u;
    Eigen::Matrix3d U;
    U << v2, u, v2.cross(u);
    Eigen::Matrix3d W;
    W << Hv2, Hu, Hv2.cross(Hu);
    HomographyDecomposition solution;
    solution.R = W * U.transpose();
    solution.n = v2.cross(u);
    solution.t_over_d = (H - solution.R) * solution.n;
    HomographyDecomposition mirrored{solution.R, -solution.t_over_d, -solution.n};
    for (auto& candidate : {solution, mirrored}) {
      const bool duplicate = std::any_of(solutions.begin(), solutions.end(),
                                         [&](const auto& s) { return same_solution(s, candidate); });
      if (!duplicate) {
        solutions.push_back(candidate);
      }
    }
  }
  return solutions;
}

std::string matrix_text(const Eigen::Matrix3d& m) {
  std::ostringstream out;
  const Eigen::IOFormat one_line(Eigen::StreamPrecision, Eigen::DontAlignCols, ", ", "; ", "", "", "[", "]");
  out << m.format(one_line);
  return out.str();
}

}  // namespace

Eigen::Matrix3d homography_from_motion(const Eigen::Matrix3d& R, const Eigen::Vector3d& t,
                                       const Eigen::Vector3d& n, double d) {
  detail::require_finite(R, "rotation R");
  detail::require_finite(t, "translation t");
  detail::require_finite(n, "plane normal n");
  detail::require_finite(d, "plane distance d");
  if (std::abs(n.norm() - 1.0) > kUnitTolerance) {
    throw InputError("plane normal n must be a unit vector (‖n‖ = " + std::to_string(n.norm()) + ")");
  }
  if (!(d > 0.0)) {
    throw InputError("plane distance d must be > 0 m (got " + std::to_string(d) + ")");
  }
  return R + t * n.transpose() / d;
}

Eigen::Matrix3d normalize_homography(const Eigen::Matrix3d& H_N) {
  detail::require_finite(H_N, "homography");
  const Eigen::Vector3d sigma = Eigen::JacobiSVD<Eigen::Matrix3d>(H_N).singularValues();
  if (!(sigma(2) > kSingularRatio * sigma(0))) {
    throw InputError("homography is singular (singular values " + std::to_string(sigma(0)) + ", " +
                     std::to_string(sigma(1)) + ", " + std::to_string(sigma(2)) + "): " + matrix_text(H_N));
  }
  const double sign = H_N.determinant() > 0.0 ? 1.0 : -1.0;
  return (sign / sigma(1)) * H_N;
}

Eigen::Matrix3d pixel_homography(const Eigen::Matrix3d& K2, const Eigen::Matrix3d& H, const Eigen::Matrix3d& K1) {
  return K2 * H * K1.inverse();
}

Eigen::Matrix3d normalized_homography(const Eigen::Matrix3d& K2, const Eigen::Matrix3d& G, const Eigen::Matrix3d& K1) {
  return K2.inverse() * G * K1;
}

std::optional<Eigen::Vector2d> transfer(const Eigen::Matrix3d& H, const Eigen::Vector2d& x1) {
  const Eigen::Vector3d x2 = H * x1.homogeneous();
  if (std::abs(x2.z()) <= std::numeric_limits<double>::epsilon() * x2.head<2>().norm()) {
    return std::nullopt;
  }
  return x2.hnormalized();
}

std::vector<HomographyDecomposition> decompose_homography(const Eigen::Matrix3d& H) {
  return decompose_homography(H, {});
}

std::vector<HomographyDecomposition> decompose_homography(const Eigen::Matrix3d& H,
                                                          std::span<const Eigen::Vector2d> reference_points) {
  for (const auto& point : reference_points) {
    detail::require_finite(point, "reference point");
  }
  auto solutions = decompose_normalized(normalize_homography(H));
  const auto plane_in_front = [&](const HomographyDecomposition& s) {
    if (reference_points.empty()) {
      return s.n.z() > 0.0;
    }
    return std::all_of(reference_points.begin(), reference_points.end(),
                       [&](const Eigen::Vector2d& m) { return s.n.dot(m.homogeneous()) > 0.0; });
  };
  std::erase_if(solutions, [&](const auto& s) { return !plane_in_front(s); });
  return solutions;
}

HomographyDecomposition select_decomposition(std::span<const HomographyDecomposition> solutions,
                                             const DecompositionPriors& priors) {
  if (solutions.empty()) {
    throw InputError("select_decomposition: no homography decomposition to choose from");
  }
  detail::require_finite(priors.camera_up, "priors.camera_up");
  detail::require_finite(priors.expected_normal, "priors.expected_normal");
  const double up_norm = priors.camera_up.norm();
  if (up_norm == 0.0 || priors.expected_normal.norm() == 0.0) {
    throw InputError("select_decomposition: priors.camera_up and priors.expected_normal must be non-zero");
  }
  const Eigen::Vector3d up = priors.camera_up / up_norm;
  const auto cost = [&](const HomographyDecomposition& s) {
    const double planarity = (s.R * up - up).norm() + std::abs(s.n.dot(up));
    double c = priors.planarity_weight * planarity + priors.normal_weight * angle_between(s.n, priors.expected_normal);
    if (priors.expected_translation && priors.expected_translation->norm() > 0.0 && s.t_over_d.norm() > 0.0) {
      c += priors.translation_weight * angle_between(s.t_over_d, *priors.expected_translation);
    }
    return c;
  };
  return *std::min_element(solutions.begin(), solutions.end(),
                           [&](const auto& a, const auto& b) { return cost(a) < cost(b); });
}

Eigen::Matrix3d planar_homography(const PlanarHomographyMotion& m) {
  detail::require_finite(Eigen::Matrix<double, 5, 1>(m.theta, m.tx_over_d, m.tz_over_d, m.nx, m.nz),
                         "planar motion (theta, tx/d, tz/d, nx, nz)");
  if (std::abs(std::hypot(m.nx, m.nz) - 1.0) > kUnitTolerance) {
    throw InputError("planar plane normal (nx, nz) must be a unit vector (‖n‖ = " +
                     std::to_string(std::hypot(m.nx, m.nz)) + ")");
  }
  const double c = std::cos(m.theta);
  const double s = std::sin(m.theta);
  Eigen::Matrix3d H;
  H << c + m.tx_over_d * m.nx, 0.0, s + m.tx_over_d * m.nz,
       0.0, 1.0, 0.0,
       -s + m.tz_over_d * m.nx, 0.0, c + m.tz_over_d * m.nz;
  return H;
}

bool has_planar_form(const Eigen::Matrix3d& H, double tolerance) {
  if (!H.allFinite()) {
    return false;
  }
  const double scale = std::abs(H(1, 1));
  const double off_form = std::max({std::abs(H(0, 1)), std::abs(H(1, 0)), std::abs(H(1, 2)), std::abs(H(2, 1))});
  return scale > 0.0 && off_form <= tolerance * scale;
}

std::vector<PlanarHomographyMotion> decompose_planar_homography(const Eigen::Matrix3d& H_N) {
  detail::require_finite(H_N, "homography");
  if (!has_planar_form(H_N, kPlanarFormTolerance)) {
    throw InputError("homography does not have the planar-motion form [[h11, 0, h13], [0, h22, 0], "
                     "[h31, 0, h33]] (THESIS §2.1): " + matrix_text(H_N));
  }
  const Eigen::Matrix3d H = H_N / H_N(1, 1);
  Eigen::Matrix2d M;
  M << H(0, 0), H(0, 2), H(2, 0), H(2, 2);
  const double A = M(0, 0) + M(1, 1);
  const double B = M(1, 0) - M(0, 1);
  const double C = M.determinant() + 1.0;
  const double rho = std::hypot(A, B);
  if (!(rho > 1e-12)) {  // A = B = 0 leaves θ undetermined
    throw InputError("planar homography is degenerate (h11 + h33 = h31 − h13 = 0): " + matrix_text(H_N));
  }
  const double beta = std::atan2(B, A);
  const double spread = std::acos(std::clamp(C / rho, -1.0, 1.0));
  std::array<double, 2> thetas{wrap_angle(-beta + spread), wrap_angle(-beta - spread)};
  const std::size_t count = spread > 0.0 ? 2 : 1;

  std::vector<PlanarHomographyMotion> motions;
  for (std::size_t i = 0; i < count; ++i) {
    const double c = std::cos(thetas[i]);
    const double s = std::sin(thetas[i]);
    Eigen::Matrix2d R2;
    R2 << c, s, -s, c;
    const Eigen::Matrix2d residual = M - R2;  // = (t/d) nᵀ, rank one
    const Eigen::Index row = residual.row(0).norm() >= residual.row(1).norm() ? 0 : 1;
    const double row_norm = residual.row(row).norm();
    if (row_norm < 1e-12) {
      motions.push_back({thetas[i], 0.0, 0.0, 0.0, 1.0});  // pure rotation: n unobservable
      continue;
    }
    Eigen::Vector2d normal = residual.row(row).transpose() / row_norm;
    if (normal.y() < 0.0) {
      normal = -normal;  // the plane is in front of camera 1 (n_z > 0)
    }
    const Eigen::Vector2d t_over_d = residual * normal;
    motions.push_back({thetas[i], t_over_d.x(), t_over_d.y(), normal.x(), normal.y()});
  }
  return motions;
}

}  // namespace vsnav::geometry
