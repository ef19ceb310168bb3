#include "vsnav/geometry/cubic_bspline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "input_checks.hpp"

namespace vsnav::geometry {

namespace {

using Bezier = std::array<Eigen::Vector2d, 4>;

constexpr double kCoincident = 1e-9;  // [m] consecutive points closer than this are one point

Eigen::Vector2d bezier_point(const Bezier& p, double s) {
  const double r = 1.0 - s;
  return r * r * r * p[0] + 3.0 * r * r * s * p[1] + 3.0 * r * s * s * p[2] + s * s * s * p[3];
}

Eigen::Vector2d bezier_derivative(const Bezier& p, double s) {
  const double r = 1.0 - s;
  return 3.0 * (r * r * (p[1] - p[0]) + 2.0 * r * s * (p[2] - p[1]) + s * s * (p[3] - p[2]));
}

Eigen::Vector2d bezier_second_derivative(const Bezier& p, double s) {
  return 6.0 * ((1.0 - s) * (p[2] - 2.0 * p[1] + p[0]) + s * (p[3] - 2.0 * p[2] + p[1]));
}

// Thomas algorithm for the spline systems: 1 on both off-diagonals, 4 on the diagonal except its first and
// last entries. `x` holds the right-hand side on entry and the solution on return; `factors` is work space.
// Stable without pivoting: both spline systems are strictly diagonally dominant.
void solve_tridiagonal(double first_diagonal, double last_diagonal, std::span<Eigen::Vector2d> x,
                       std::vector<double>& factors) {
  const std::size_t n = x.size();
  factors.resize(n);
  const auto diagonal = [&](std::size_t i) { return i == 0 ? first_diagonal : (i + 1 == n ? last_diagonal : 4.0); };
  factors[0] = 1.0 / diagonal(0);
  x[0] *= factors[0];
  for (std::size_t i = 1; i < n; ++i) {
    const double pivot = diagonal(i) - factors[i - 1];
    factors[i] = 1.0 / pivot;
    x[i] = (x[i] - x[i - 1]) / pivot;
  }
  for (std::size_t i = n - 1; i-- > 0;) {
    x[i] -= factors[i] * x[i + 1];
  }
}

// The de Boor points B₀ … B_n in `B`, then the Bézier segments.
void segments_from_de_boor_points(const std::vector<Eigen::Vector2d>& S, std::vector<Eigen::Vector2d>& B,
                                  std::vector<double>& factors, std::vector<Bezier>& segments) {
  const std::size_t n = S.size() - 1;
  B.resize(n + 1);
  B.front() = S.front();
  B.back() = S.back();
  if (n >= 2) {
    for (std::size_t i = 1; i < n; ++i) {
      B[i] = 6.0 * S[i];
    }
    B[1] -= S.front();
    B[n - 1] -= S.back();
    solve_tridiagonal(4.0, 4.0, std::span(B).subspan(1, n - 1), factors);  // the unknowns B₁ … B_{n−1}
  }
  segments.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    segments[i] = {S[i], (2.0 * B[i] + B[i + 1]) / 3.0, (B[i] + 2.0 * B[i + 1]) / 3.0, S[i + 1]};
  }
}

// The tangents D₀ … D_n in `D`, then the Bézier segments.
void segments_from_tangents(const std::vector<Eigen::Vector2d>& S, std::vector<Eigen::Vector2d>& D,
                            std::vector<double>& factors, std::vector<Bezier>& segments) {
  const std::size_t n = S.size() - 1;
  D.resize(n + 1);
  D.front() = 3.0 * (S[1] - S[0]);
  D.back() = 3.0 * (S[n] - S[n - 1]);
  for (std::size_t i = 1; i < n; ++i) {
    D[i] = 3.0 * (S[i + 1] - S[i - 1]);
  }
  solve_tridiagonal(2.0, 2.0, D, factors);
  segments.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    segments[i] = {S[i], S[i] + D[i] / 3.0, S[i + 1] - D[i + 1] / 3.0, S[i + 1]};
  }
}

// Minimizes ‖B(s) − q‖² over [lo, hi] from s0: safeguarded Newton on g(s) = (B(s) − q)·B′(s), falling back
// to bisection whenever the Newton step leaves the bracket.
double closest_parameter_in(const Bezier& bezier, const Eigen::Vector2d& q, double lo, double hi, double s0) {
  const auto g = [&](double s) { return (bezier_point(bezier, s) - q).dot(bezier_derivative(bezier, s)); };
  const double g_lo = g(lo);
  const double g_hi = g(hi);
  if (g_lo >= 0.0) {
    return lo;  // distance increasing from lo on
  }
  if (g_hi <= 0.0) {
    return hi;  // distance decreasing up to hi
  }
  double a = lo;
  double b = hi;
  double s = s0;
  for (int iteration = 0; iteration < 60; ++iteration) {
    const Eigen::Vector2d offset = bezier_point(bezier, s) - q;
    const Eigen::Vector2d d1 = bezier_derivative(bezier, s);
    const double gs = offset.dot(d1);
    if (gs < 0.0) {
      a = s;
    } else {
      b = s;
    }
    const double dg = d1.squaredNorm() + offset.dot(bezier_second_derivative(bezier, s));
    const double newton = s - gs / dg;
    const double next = (dg > 0.0 && newton > a && newton < b) ? newton : 0.5 * (a + b);
    if (std::abs(next - s) < 1e-15) {
      return next;
    }
    s = next;
  }
  return s;
}


// 5-point Gauss–Legendre estimate of ∫ ‖B′(s)‖ ds over [a, b].
double gauss_legendre_speed(const Bezier& bezier, double a, double b) {
  constexpr std::array<double, 5> nodes{-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                        0.9061798459386640};
  constexpr std::array<double, 5> weights{0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                          0.4786286704993665, 0.2369268850561891};
  const double mid = 0.5 * (a + b);
  const double half = 0.5 * (b - a);
  double sum = 0.0;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    sum += weights[k] * bezier_derivative(bezier, mid + half * nodes[k]).norm();
  }
  return half * sum;
}

// Arc length of a Bézier segment over [a, b], halving the interval until the two halves agree with the
// whole: the speed is smooth except near a point where it almost vanishes (a sharp turn), where a fixed
// rule would be off by 1e-4 relative.
double adaptive_speed_integral(const Bezier& bezier, double a, double b, double whole, int depth) {
  const double mid = 0.5 * (a + b);
  const double left = gauss_legendre_speed(bezier, a, mid);
  const double right = gauss_legendre_speed(bezier, mid, b);
  if (depth == 0 || std::abs(left + right - whole) <= 1e-13 * std::max(1.0, whole)) {
    return left + right;
  }
  return adaptive_speed_integral(bezier, a, mid, left, depth - 1) +
         adaptive_speed_integral(bezier, mid, b, right, depth - 1);
}

double speed_integral(const Bezier& bezier, double a, double b) {
  return adaptive_speed_integral(bezier, a, b, gauss_legendre_speed(bezier, a, b), 30);
}

}  // namespace

CubicBSpline::CubicBSpline(std::span<const Eigen::Vector2d> points, SplineMethod method) { assign(points, method); }

void CubicBSpline::assign(std::span<const Eigen::Vector2d> points, SplineMethod method) {
  std::size_t distinct = 0;
  const Eigen::Vector2d* last = nullptr;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      detail::require_finite(points[i], "spline point " + std::to_string(i));  // throws with the index
    }
    if (last == nullptr || (points[i] - *last).norm() > kCoincident) {
      last = &points[i];
      ++distinct;
    }
  }
  if (distinct < 2) {
    throw InputError("a cubic B-spline needs at least 2 distinct points (got " + std::to_string(points.size()) +
                     " points, " + std::to_string(distinct) + " distinct)");
  }
  points_.clear();
  for (const Eigen::Vector2d& point : points) {
    if (points_.empty() || (point - points_.back()).norm() > kCoincident) {
      points_.push_back(point);
    }
  }
  if (method == SplineMethod::de_boor_points) {
    segments_from_de_boor_points(points_, solution_, factors_, segments_);
  } else {
    segments_from_tangents(points_, solution_, factors_, segments_);
  }
}

CubicBSpline::Local CubicBSpline::locate(double u) const {
  detail::require_finite(u, "spline parameter");
  const double clamped = std::clamp(u, 0.0, max_parameter());
  const auto segment = std::min(static_cast<std::size_t>(clamped), segments_.size() - 1);
  return {segment, clamped - static_cast<double>(segment)};
}

Eigen::Vector2d CubicBSpline::point(double u) const {
  const auto [segment, s] = locate(u);
  return bezier_point(segments_[segment], s);
}

Eigen::Vector2d CubicBSpline::derivative(double u) const {
  const auto [segment, s] = locate(u);
  return bezier_derivative(segments_[segment], s);
}

Eigen::Vector2d CubicBSpline::second_derivative(double u) const {
  const auto [segment, s] = locate(u);
  return bezier_second_derivative(segments_[segment], s);
}

double CubicBSpline::tangent_angle(double u) const {
  const Eigen::Vector2d d = derivative(u);
  return std::atan2(d.y(), d.x());
}

double CubicBSpline::curvature(double u) const {
  const auto [segment, s] = locate(u);
  const Eigen::Vector2d d1 = bezier_derivative(segments_[segment], s);
  const Eigen::Vector2d d2 = bezier_second_derivative(segments_[segment], s);
  const double speed = d1.norm();
  if (speed == 0.0) {
    return 0.0;
  }
  return (d1.x() * d2.y() - d1.y() * d2.x()) / (speed * speed * speed);
}

CurveProjection CubicBSpline::project(const Eigen::Vector2d& query) const {
  detail::require_finite(query, "projected point");
  // Dense enough that each sampling interval holds at most one local minimum of the distance for any
  // boundary a laser scan produces; each sampled local minimum is then refined to machine precision.
  constexpr int samples = 16;
  double best_u = 0.0;
  double best_distance_sq = std::numeric_limits<double>::infinity();
  std::array<double, samples + 1> distance_sq{};
  for (std::size_t segment = 0; segment < segments_.size(); ++segment) {
    const Bezier& bezier = segments_[segment];
    for (int k = 0; k <= samples; ++k) {
      distance_sq[k] = (bezier_point(bezier, static_cast<double>(k) / samples) - query).squaredNorm();
    }
    for (int k = 0; k <= samples; ++k) {
      const bool local_minimum = (k == 0 || distance_sq[k] <= distance_sq[k - 1]) &&
                                 (k == samples || distance_sq[k] <= distance_sq[k + 1]);
      if (!local_minimum) {
        continue;
      }
      const double lo = static_cast<double>(std::max(k - 1, 0)) / samples;
      const double hi = static_cast<double>(std::min(k + 1, samples)) / samples;
      const double s = closest_parameter_in(bezier, query, lo, hi, static_cast<double>(k) / samples);
      const double d_sq = (bezier_point(bezier, s) - query).squaredNorm();
      if (d_sq < best_distance_sq) {
        best_distance_sq = d_sq;
        best_u = static_cast<double>(segment) + s;
      }
    }
  }
  CurveProjection projection;
  projection.parameter = best_u;
  projection.point = point(best_u);
  const Eigen::Vector2d tangent = derivative(best_u);
  const Eigen::Vector2d offset = query - projection.point;
  const double side = tangent.x() * offset.y() - tangent.y() * offset.x();
  projection.signed_distance = side >= 0.0 ? offset.norm() : -offset.norm();
  projection.tangent_angle = std::atan2(tangent.y(), tangent.x());
  projection.curvature = curvature(best_u);
  return projection;
}

double CubicBSpline::length() const { return length(0.0, max_parameter()); }

double CubicBSpline::length(double u0, double u1) const {
  if (u1 < u0) {
    return -length(u1, u0);
  }
  detail::require_finite(u0, "spline parameter");
  detail::require_finite(u1, "spline parameter");
  const double from = std::clamp(u0, 0.0, max_parameter());
  const double to = std::clamp(u1, 0.0, max_parameter());
  double total = 0.0;
  for (std::size_t segment = 0; segment < segments_.size(); ++segment) {
    const double begin = std::max(from, static_cast<double>(segment)) - static_cast<double>(segment);
    const double end = std::min(to, static_cast<double>(segment + 1)) - static_cast<double>(segment);
    if (end > begin) {
      total += speed_integral(segments_[segment], begin, end);
    }
  }
  return total;
}

}  // namespace vsnav::geometry
