#pragma once

// Private to the sim module: shapes the random scenario generators
// (indoor_scenarios.cpp, route_scenarios.cpp) draw their drafts with.

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "random_draws.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/sim/scenario.hpp"

namespace vsnav::sim::detail {

/// The closed polyline of the axis-aligned rectangle [x0, x1] × [y0, y1].
inline std::vector<Eigen::Vector2d> rectangle(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}};
}

/// A robot pose at `position` with `poster` straight ahead (±8°).
inline geometry::Pose2 start_facing(Rng &rng, const Eigen::Vector2d &position, const Poster &poster) {
  const Eigen::Vector2d to_poster = poster.center.head<2>() - position;
  const double jitter = uniform(rng, -geometry::deg_to_rad(8.0), geometry::deg_to_rad(8.0));
  const double heading = std::atan2(to_poster.y(), to_poster.x()) + jitter;
  return {position.x(), position.y(), file_angle(geometry::wrap_angle(heading))};
}

}  // namespace vsnav::sim::detail
