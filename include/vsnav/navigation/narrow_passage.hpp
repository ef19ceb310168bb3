#pragma once

// Going round an obstacle through a passage narrower than its envelope (a post in a corridor, a box near a wall):
// following ξ₀ at d₀ from the obstacle would put the robot against the other side, so the robot follows the middle
// of the passage instead. The passage is measured along the avoided boundary's outward normal through the robot:
// from the boundary, past the robot, to the nearest point of anything else within ±30° of that normal.

#include <Eigen/Core>
#include <cstddef>
#include <optional>

#include "vsnav/laser/point_groups.hpp"

namespace vsnav::navigation {

/// [m] Half the width of the passage between the avoided obstacle and what is across from it, when that width is
/// under 2·`d0`; nothing when the passage is wider (ξ₀ keeps d₀ to both sides) or nothing is across. `robot` and
/// `closest_point` (the avoided boundary's point nearest to the robot) in the frame of `clusters` (the scan's
/// obstacles, `avoided` the index of the avoided one) and of `remembered` (points of earlier scans, may be null).
std::optional<double> passage_half_width(const Eigen::Vector2d& robot, const Eigen::Vector2d& closest_point,
                                         const laser::PointGroups& clusters, std::size_t avoided,
                                         const laser::PointGroups* remembered, double d0);

}  // namespace vsnav::navigation
