#pragma once

// Sliding along the margin. In a passage narrower than 2 d₀ the avoidance follows its middle, and eq. 2.11 comes
// back to a line at α ≈ kδ/(1 + 2k): off the middle towards an obstacle, the robot meets the margin (the robot's
// radius plus safety.min_clearance from a point) still turning into it, and the safety guard turns it out as fast
// as the law turns it in: it stands. Within a band of the margin, a turn of the law into the nearest point becomes
// a turn to the direction along it (at right angles to that point, on the way round's side): the robot goes on at
// the margin instead of into it, and the law takes over again once it is clear.

#include <Eigen/Core>
#include <optional>

#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/pose2.hpp"

namespace vsnav::navigation {

struct MarginSlideParams {
  double margin = 0.0;  //!< [m] from an obstacle point to the robot's centre: robot radius + safety.min_clearance
  double band = 0.03;   //!< [m] the slide acts within margin + band of the nearest point; 0: never
  double gain = 2.0;    //!< [1/s] ω = gain · (the turn to the direction along the point)
  /// [rad] only while the robot heads within this of the way round: a robot turned against it is turning round
  double max_heading_error = 0.25 * geometry::pi;
};

/// ω [rad/s] in place of the law's `law_angular` when the slide acts, else nothing. `robot` and `nearest_point`
/// (the obstacle point nearest the robot) in one frame; `way_round_angle` [rad] the direction the robot goes round in
/// there. It acts when the point is ahead within margin + band, the law turns towards it, the direction along it
/// agrees with the way round, and the robot heads within max_heading_error of the way round.
std::optional<double> margin_slide_angular(const geometry::Pose2& robot, const Eigen::Vector2d& nearest_point,
                                           double way_round_angle, double law_angular,
                                           const MarginSlideParams& params);

}  // namespace vsnav::navigation
