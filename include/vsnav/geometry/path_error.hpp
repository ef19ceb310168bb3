#pragma once

// What control laws consume: the robot's error with respect to a path (THESIS §5), whoever computed
// the path (a straight line, an obstacle's B-spline boundary, an envelope around it).

#include <Eigen/Core>

namespace vsnav::geometry {

/// The closest point of a path to a query point.
struct CurveProjection {
  double parameter = 0.0;                        //!< curve parameter of the closest point
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  //!< [m] the closest point
  double signed_distance = 0.0;  //!< [m] ‖query − point‖, > 0 when the query is left of the path direction
  double tangent_angle = 0.0;    //!< [rad] direction of the path at the point (of increasing parameter)
  double curvature = 0.0;        //!< [1/m] signed curvature at the point, > 0 turning left
};

/// The error vector (δ, α, χ) of THESIS §5 for a robot at a projection.
struct PathError {
  double lateral_distance = 0.0;  //!< δ [m], > 0 when the robot is left of the path direction
  double heading_error = 0.0;     //!< α = θ − θ_path [rad], in [−π, π]
  double curvature = 0.0;         //!< χ [1/m] of the path at the projection, > 0 for a left-turning path
};

/// (δ, α, χ) of a robot with heading `robot_heading` [rad] whose position projects at `projection`.
PathError path_error(const CurveProjection& projection, double robot_heading);

/// Projection of `query` on the infinite straight line through `point` with direction `direction`
/// (any non-zero length; throws InputError otherwise). The parameter is the arc length from `point`.
CurveProjection project_on_line(const Eigen::Vector2d& query, const Eigen::Vector2d& point,
                                const Eigen::Vector2d& direction);

}  // namespace vsnav::geometry
