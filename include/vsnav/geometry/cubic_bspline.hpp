#pragma once

// The natural interpolating cubic spline of THESIS §4.7 (Appendix A): the smooth obstacle boundary that the
// robot follows while it goes round an obstacle.

#include <Eigen/Core>
#include <array>
#include <span>
#include <vector>

#include "vsnav/geometry/path_error.hpp"

namespace vsnav::geometry {

/// The two equivalent constructions of THESIS §4.7. Both solve a tridiagonal, strictly diagonally dominant
/// system in O(n) (Thomas algorithm) and give the same curve.
enum class SplineMethod {
  de_boor_points,  //!< B₀ = S₀, B_n = S_n, S_i = (B_{i−1} + 4B_i + B_{i+1})/6
  tangents,        //!< 2D₀ + D₁ = 3(S₁ − S₀), D_{i−1} + 4D_i + D_{i+1} = 3(S_{i+1} − S_{i−1}), D_{n−1} + 2D_n = 3(S_n − S_{n−1})
};

/// A C² piecewise-cubic curve through the points S₀ … S_n in order, with zero second derivative at both
/// ends ("natural", "relaxed"). Segment i is the cubic Bézier curve from S_i to S_{i+1}; the parameter u runs
/// over [0, n], segment i covering [i, i + 1]. Parameters outside [0, n] are clamped to it.
///
/// Input rules: consecutive points closer than 1e-9 m are merged (a repeated point adds nothing to the
/// curve and would leave a tangent undefined); at least two distinct points must remain. Two points give
/// the straight segment; collinear points give a straight curve (curvature 0). Non-finite points throw.
class CubicBSpline {
 public:
  /// Throws InputError for fewer than two distinct points or a non-finite point.
  explicit CubicBSpline(std::span<const Eigen::Vector2d> points, SplineMethod method = SplineMethod::de_boor_points);

  /// Rebuilds the curve through new points, as the constructor does, reusing this object's storage: once it
  /// has held as many points, assign() allocates nothing (a laser pipeline rebuilds boundaries every scan).
  /// Throws as the constructor does and then leaves the curve unchanged.
  void assign(std::span<const Eigen::Vector2d> points, SplineMethod method = SplineMethod::de_boor_points);

  /// The interpolated points S₀ … S_n (after merging repeats).
  const std::vector<Eigen::Vector2d>& points() const { return points_; }

  /// The Bézier control polygon (P₀, P₁, P₂, P₃) of every segment.
  const std::vector<std::array<Eigen::Vector2d, 4>>& segments() const { return segments_; }

  std::size_t segment_count() const { return segments_.size(); }
  double max_parameter() const { return static_cast<double>(segments_.size()); }

  Eigen::Vector2d point(double u) const;              //!< [m]
  Eigen::Vector2d derivative(double u) const;         //!< [m] per unit of u
  Eigen::Vector2d second_derivative(double u) const;  //!< [m] per unit of u²
  double tangent_angle(double u) const;               //!< [rad] direction of increasing u
  double curvature(double u) const;                   //!< [1/m] signed, > 0 turning left

  /// The closest point of the whole curve to `query`, searched over every segment (so a curve that folds
  /// back is handled) and including the end points: the signed distance is > 0 when the query is left of
  /// the direction of increasing u. Beyond an end, the closest point is that end.
  CurveProjection project(const Eigen::Vector2d& query) const;

  /// Arc length [m] of the whole curve, and between two parameters (negative when u1 < u0).
  double length() const;
  double length(double u0, double u1) const;

 private:
  struct Local {
    std::size_t segment;
    double s;  // ∈ [0, 1]
  };
  Local locate(double u) const;

  std::vector<Eigen::Vector2d> points_;
  std::vector<std::array<Eigen::Vector2d, 4>> segments_;
  // Work space of the tridiagonal solve, kept so that assign() does not allocate.
  std::vector<Eigen::Vector2d> solution_;
  std::vector<double> factors_;
};

}  // namespace vsnav::geometry
