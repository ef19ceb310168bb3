#pragma once

// The error vector (δ, α, χ) of THESIS §5 between the robot and an obstacle's boundary ξ_obs (the B-spline of
// step 7) or one of its envelopes ξ₀, ξ₊: what the path-following avoidance law consumes.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "vsnav/geometry/circumnavigation.hpp"
#include "vsnav/geometry/cubic_bspline.hpp"
#include "vsnav/geometry/path_error.hpp"
#include "vsnav/geometry/pose2.hpp"

namespace vsnav::laser {

/// The sense in which the robot goes round the obstacle (geometry's, shared with the control module):
/// clockwise keeps the obstacle on the robot's right and runs along the boundary in the direction of
/// increasing spline parameter (a scan's beam order).
using geometry::Circumnavigation;

/// The two envelopes of THESIS §5, offset curves on the sensor's side of the boundary with round caps of the
/// same radius around its end points, so that the robot can go round the ends of the visible part. The
/// defaults are the navigator's (geometry/circumnavigation.hpp).
struct EnvelopeDistances {
  double inner = geometry::kDefaultEnvelopeD0;     //!< d₀ [m]: ξ₀, the path followed while going round; 0 < d₀ < d₊
  double outer = geometry::kDefaultEnvelopeDPlus;  //!< d₊ [m]: ξ₊, inside which the obstacle is dangerous (λ > 0)
};

/// Throws ConfigError (`laser.envelopes.inner` / `.outer`) unless 0 < inner < outer, both finite.
void validate(const EnvelopeDistances& envelopes);

/// The errors of a robot pose with respect to one obstacle, for one sense of circumnavigation.
///
/// Signs (THESIS §5, the convention of geometry::PathError): the path runs in the sense of circumnavigation;
/// δ > 0 when the robot is left of it, α = θ − θ_path, χ > 0 where the path turns left. Going round
/// clockwise the robot is on the path's left, so δ_obs = +distance outside the obstacle; counter-clockwise
/// δ_obs = −distance. On an envelope at distance d: δ = δ_obs ∓ d (− clockwise, + counter-clockwise: 0 on
/// the envelope), α = α_obs and χ = χ_obs / (1 ∓ χ_obs d), i.e. 1/(r_obs + d) with r_obs = 1/χ_obs for a
/// counter-clockwise turn, the offset curve's curvature.
///
/// Beyond an end of the boundary (on_end_cap) the closest point is that end point E: the envelopes there are
/// circles of radius d around E, travelled in the sense of circumnavigation (χ = ∓1/d), and the boundary
/// itself reduces to E, for which χ_obs is the curvature ∓1/‖robot − E‖ of the circle around E through the
/// robot (0 on E); a point has no curvature in the path-following model, so steer by the envelopes there.
///
/// The errors obey the path-following kinematics δ̇ = υ sin α, α̇ = ω − χ υ cos α / (1 − χ δ) (tested).
struct ObstacleBoundaryErrors {
  geometry::PathError boundary;        //!< (δ_obs, α_obs, χ_obs) on ξ_obs
  geometry::PathError inner_envelope;  //!< (δ, α, χ) on ξ₀
  geometry::PathError outer_envelope;  //!< (δ, α, χ) on ξ₊
  double distance = 0.0;               //!< [m] |δ_obs|: distance from the robot to the visible boundary
  Eigen::Vector2d closest_point = Eigen::Vector2d::Zero();  //!< [m] the robot's orthogonal projection on ξ_obs
  double parameter = 0.0;              //!< spline parameter of closest_point
  bool on_end_cap = false;             //!< the robot is beyond an end of the boundary
};

/// The errors of the robot at `frame_T_robot` (its pose in the frame of the boundary's points: the robot
/// frame at the time of the scan, for an ObstacleModel) for going round `boundary` in `direction`. The
/// boundary's sensor side is the left of its increasing parameter (true of every ObstacleModel boundary).
/// Throws InputError for a non-finite pose or invalid envelopes (validate).
ObstacleBoundaryErrors obstacle_boundary_errors(const geometry::CubicBSpline& boundary,
                                                const geometry::Pose2& frame_T_robot, Circumnavigation direction,
                                                const EnvelopeDistances& envelopes = {});

/// The sense in which the robot's heading already runs along the boundary at its closest point: clockwise
/// when the heading is within 90° of the direction of increasing parameter there. A robot heading straight
/// at the boundary goes clockwise.
Circumnavigation heading_circumnavigation(const geometry::CubicBSpline& boundary, const geometry::Pose2& frame_T_robot);

/// Points of the envelope at `distance` [m] > 0 for drawing: the round cap behind the first point, the offset
/// curve on the sensor's side, the round cap behind the last point, in the clockwise sense, with
/// `samples_per_piece` ≥ 1 intervals per spline segment and per cap.
std::vector<Eigen::Vector2d> envelope_polyline(const geometry::CubicBSpline& boundary, double distance,
                                               std::size_t samples_per_piece = 16);

}  // namespace vsnav::laser
