#include "vsnav/vision/homography_fit.hpp"

#include <Eigen/Geometry>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <vector>

#include "vsnav/error.hpp"
#include "vsnav/geometry/homography.hpp"

namespace vsnav::vision {
namespace {

// Hartley's conditioning: T maps the points to centroid 0 and mean distance √2.
Eigen::Matrix3d conditioning(std::span<const PointMatch> matches, bool use_ref) {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const PointMatch& m : matches) {
    centroid += use_ref ? m.ref : m.cur;
  }
  centroid /= static_cast<double>(matches.size());
  double mean_distance = 0.0;
  for (const PointMatch& m : matches) {
    mean_distance += ((use_ref ? m.ref : m.cur) - centroid).norm();
  }
  mean_distance /= static_cast<double>(matches.size());
  const double scale = mean_distance > 1e-12 ? std::sqrt(2.0) / mean_distance : 1.0;
  Eigen::Matrix3d T;
  T << scale, 0.0, -scale * centroid.x(), 0.0, scale, -scale * centroid.y(), 0.0, 0.0, 1.0;
  return T;
}

// Twice the signed area of the triangle abc.
double doubled_area(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

// A minimal 4-point sample is degenerate when three of its points are (nearly) collinear in either image:
// the homography is then not determined. "Nearly": the triangle's area is below 1e-6 of the squared size
// of the sample (conditioned coordinates have size ~1).
bool has_collinear_triple(std::span<const Eigen::Vector2d> points) {
  const auto n = points.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      for (std::size_t k = j + 1; k < n; ++k) {
        if (std::abs(doubled_area(points[i], points[j], points[k])) < 1e-6) {
          return true;
        }
      }
    }
  }
  return false;
}

}  // namespace

double transfer_error_squared(const Eigen::Matrix3d& cur_H_ref, const PointMatch& match) {
  const Eigen::Vector3d mapped = cur_H_ref * match.ref.homogeneous();
  const double scale = std::max({std::abs(mapped.x()), std::abs(mapped.y()), 1.0});
  if (std::abs(mapped.z()) < 1e-12 * scale) {
    return std::numeric_limits<double>::infinity();
  }
  return (mapped.hnormalized() - match.cur).squaredNorm();
}

std::optional<Eigen::Matrix3d> fit_full_homography(std::span<const PointMatch> matches) {
  if (matches.size() < 4) {
    return std::nullopt;
  }
  const Eigen::Matrix3d T_ref = conditioning(matches, true);
  const Eigen::Matrix3d T_cur = conditioning(matches, false);
  // Accumulating AᵀA directly (9×9) keeps the cost linear in N without forming the 2N×9 matrix.
  Eigen::Matrix<double, 9, 9> AtA = Eigen::Matrix<double, 9, 9>::Zero();
  std::vector<Eigen::Vector2d> conditioned_ref;
  std::vector<Eigen::Vector2d> conditioned_cur;
  conditioned_ref.reserve(matches.size());
  conditioned_cur.reserve(matches.size());
  for (const PointMatch& m : matches) {
    const Eigen::Vector3d p = T_ref * m.ref.homogeneous();
    const Eigen::Vector3d q = T_cur * m.cur.homogeneous();
    conditioned_ref.push_back(p.head<2>());
    conditioned_cur.push_back(q.head<2>());
    // Rows of q × (H p) = 0 for h = (row 0, row 1, row 2).
    Eigen::Matrix<double, 9, 1> r1;
    Eigen::Matrix<double, 9, 1> r2;
    r1 << 0.0, 0.0, 0.0, -p.x(), -p.y(), -1.0, q.y() * p.x(), q.y() * p.y(), q.y();
    r2 << p.x(), p.y(), 1.0, 0.0, 0.0, 0.0, -q.x() * p.x(), -q.x() * p.y(), -q.x();
    AtA.selfadjointView<Eigen::Lower>().rankUpdate(r1);
    AtA.selfadjointView<Eigen::Lower>().rankUpdate(r2);
  }
  if (matches.size() == 4 && (has_collinear_triple(conditioned_ref) || has_collinear_triple(conditioned_cur))) {
    return std::nullopt;
  }
  Eigen::Matrix<double, 9, 1> h;
  if (matches.size() == 4) {
    // The minimal sample: the SVD of the 8×9 system itself, whose conditioning is not squared as AᵀA's
    // is (exact data then gives an exact model to ~1e-9 px).
    Eigen::Matrix<double, 8, 9> A;
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector2d& p = conditioned_ref[static_cast<std::size_t>(i)];
      const Eigen::Vector2d& q = conditioned_cur[static_cast<std::size_t>(i)];
      A.row(2 * i) << 0.0, 0.0, 0.0, -p.x(), -p.y(), -1.0, q.y() * p.x(), q.y() * p.y(), q.y();
      A.row(2 * i + 1) << p.x(), p.y(), 1.0, 0.0, 0.0, 0.0, -q.x() * p.x(), -q.x() * p.y(), -q.x();
    }
    const Eigen::JacobiSVD<Eigen::Matrix<double, 8, 9>> svd(A, Eigen::ComputeFullV);
    // Rank 8 (a one-dimensional null space), else the sample does not determine H.
    if (svd.singularValues()(7) <= 1e-9 * svd.singularValues()(0)) {
      return std::nullopt;
    }
    h = svd.matrixV().col(8);
  } else {
    AtA = AtA.selfadjointView<Eigen::Lower>();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 9, 9>> eigen(AtA);
    // A one-dimensional null space: the second-smallest eigenvalue must stand clear of the smallest.
    if (eigen.info() != Eigen::Success || eigen.eigenvalues()(1) <= 1e-12 * eigen.eigenvalues()(8)) {
      return std::nullopt;
    }
    h = eigen.eigenvectors().col(0);
  }
  Eigen::Matrix3d conditioned_H;
  conditioned_H << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), h(8);
  Eigen::Matrix3d H = T_cur.inverse() * conditioned_H * T_ref;
  const double norm = H.norm();
  if (!(norm > 0.0) || !H.allFinite()) {
    return std::nullopt;
  }
  H /= norm;
  if (std::abs(H.determinant()) < 1e-14) {
    return std::nullopt;
  }
  return H;
}

std::optional<Eigen::Matrix3d> fit_planar_homography(std::span<const PointMatch> matches) {
  if (matches.size() < 2) {
    return std::nullopt;
  }
  Eigen::Matrix<double, 5, 5> AtA = Eigen::Matrix<double, 5, 5>::Zero();
  for (const PointMatch& m : matches) {
    // Homogeneous normalized points with z = 1 (THESIS §2.1 keeps z₁, z₂ general; here they are 1).
    const double x1 = m.ref.x();
    const double y1 = m.ref.y();
    const double x2 = m.cur.x();
    const double y2 = m.cur.y();
    Eigen::Matrix<double, 5, 1> r1;
    Eigen::Matrix<double, 5, 1> r2;
    r1 << 0.0, 0.0, -y1, x1 * y2, y2;
    r2 << x1, 1.0, 0.0, -x1 * x2, -x2;
    AtA.selfadjointView<Eigen::Lower>().rankUpdate(r1);
    AtA.selfadjointView<Eigen::Lower>().rankUpdate(r2);
  }
  AtA = AtA.selfadjointView<Eigen::Lower>();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 5, 5>> eigen(AtA);
  if (eigen.info() != Eigen::Success || eigen.eigenvalues()(1) <= 1e-12 * eigen.eigenvalues()(4)) {
    return std::nullopt;
  }
  const Eigen::Matrix<double, 5, 1> h = eigen.eigenvectors().col(0);
  if (std::abs(h(2)) < 1e-9) {
    return std::nullopt;
  }
  Eigen::Matrix3d H;
  H << h(0), 0.0, h(1), 0.0, h(2), 0.0, h(3), 0.0, h(4);
  H /= h(2);
  if (!H.allFinite() || std::abs(H.determinant()) < 1e-12) {
    return std::nullopt;
  }
  return H;
}

Eigen::Matrix3d refine_homography(const Eigen::Matrix3d& cur_H_ref, std::span<const PointMatch> matches,
                                  HomographyForm form, int max_iterations) {
  // H = H_fixed + Σ pᵢ Eᵢ: the free entries, in row-major index, for each form.
  const bool planar = form == HomographyForm::planar;
  const int pivot = planar ? 4 : 8;  // the entry scaled to 1: h22 (planar) or h33 (full)
  const double pivot_value = cur_H_ref(pivot / 3, pivot % 3);
  if (std::abs(pivot_value) < 1e-12 * cur_H_ref.norm() || !cur_H_ref.allFinite()) {
    throw InputError(std::string("refine_homography: the initial homography has h") + (planar ? "22" : "33") +
                     " = 0 (or a non-finite entry); it cannot be scaled to the refined form");
  }
  const Eigen::Matrix3d start = cur_H_ref / pivot_value;
  if (planar && !geometry::has_planar_form(start, 1e-6)) {
    throw InputError("refine_homography: the initial homography lacks the planar form of THESIS §2.1");
  }
  static constexpr int kFullFree[8] = {0, 1, 2, 3, 4, 5, 6, 7};
  static constexpr int kPlanarFree[4] = {0, 2, 6, 8};
  const std::span<const int> free = planar ? std::span<const int>(kPlanarFree) : std::span<const int>(kFullFree);
  const int P = static_cast<int>(free.size());

  const auto cost_of = [&](const Eigen::Matrix3d& H) {
    double cost = 0.0;
    for (const PointMatch& m : matches) {
      cost += transfer_error_squared(H, m);
    }
    return cost;
  };

  Eigen::Matrix3d H = start;
  double cost = cost_of(H);
  double damping = 1e-3;
  for (int iteration = 0; iteration < max_iterations && std::isfinite(cost); ++iteration) {
    Eigen::MatrixXd JtJ = Eigen::MatrixXd::Zero(P, P);
    Eigen::VectorXd Jtr = Eigen::VectorXd::Zero(P);
    Eigen::MatrixXd J(2, P);
    for (const PointMatch& m : matches) {
      const Eigen::Vector3d x = m.ref.homogeneous();
      const Eigen::Vector3d w = H * x;
      const double u = w.x() / w.z();
      const double v = w.y() / w.z();
      // ∂(u, v)/∂H: du/dH_0j = x_j/w_z, du/dH_2j = −u x_j/w_z; dv/dH_1j = x_j/w_z, dv/dH_2j = −v x_j/w_z.
      for (int c = 0; c < P; ++c) {
        const int row = free[c] / 3;
        const double xj = x(free[c] % 3) / w.z();
        J(0, c) = row == 0 ? xj : (row == 2 ? -u * xj : 0.0);
        J(1, c) = row == 1 ? xj : (row == 2 ? -v * xj : 0.0);
      }
      const Eigen::Vector2d residual(u - m.cur.x(), v - m.cur.y());
      JtJ.noalias() += J.transpose() * J;
      Jtr.noalias() += J.transpose() * residual;
    }
    bool improved = false;
    while (damping < 1e12) {
      Eigen::MatrixXd A = JtJ;
      A.diagonal() *= 1.0 + damping;
      const Eigen::VectorXd step = A.ldlt().solve(-Jtr);
      Eigen::Matrix3d candidate = H;
      for (int c = 0; c < P; ++c) {
        candidate(free[c] / 3, free[c] % 3) += step(c);
      }
      const double candidate_cost = cost_of(candidate);
      if (candidate_cost < cost) {
        const double gain = (cost - candidate_cost) / std::max(cost, 1e-300);
        H = candidate;
        cost = candidate_cost;
        damping = std::max(damping / 10.0, 1e-9);
        improved = gain > 1e-12;
        break;
      }
      damping *= 10.0;
    }
    if (!improved) {
      break;
    }
  }
  return H;
}

}  // namespace vsnav::vision
