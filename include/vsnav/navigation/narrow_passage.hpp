#pragma once

// Going round an obstacle through a passage narrower than its envelope (a post in a corridor, a box near a wall):
// following ξ₀ at d₀ from the obstacle would put the robot against the other side, so the robot follows the middle
// of the passage instead. The passage is measured from the avoided obstacle's point nearest the robot to the
// nearest point of anything else within ±60° of the direction from that point to the robot: the other side of
// a corridor beside a post, or a door's other jamb as the robot comes to the door. Each side is located by the
// returns round its nearest one, not by that one alone (the nearest of many noisy returns is short of the surface,
// and an outlier return is not a surface). Its middle is the line of points
// as far from one side as from the other, linearised at the robot: a circle of radius width / 2 round a post would
// run into the wall beside it, and round a jamb would cross the door askew; the middle line does neither.

#include <Eigen/Core>
#include <cstddef>
#include <optional>

#include "vsnav/geometry/path_error.hpp"
#include "vsnav/geometry/pose2.hpp"
#include "vsnav/laser/point_groups.hpp"

namespace vsnav::navigation {

/// A passage between the avoided obstacle and what is across from it, in the frame of the scan's points.
struct NarrowPassage {
  Eigen::Vector2d avoided_point = Eigen::Vector2d::Zero();  //!< [m] the avoided obstacle's surface nearest the robot
  Eigen::Vector2d across_point = Eigen::Vector2d::Zero();   //!< [m] the other side's surface across from it
  double width = 0.0;  //!< [m] from one point to the other

  /// [m] halfway between the two sides.
  Eigen::Vector2d middle() const { return 0.5 * (avoided_point + across_point); }
};

/// The passage at `robot` when it is narrower than 2·`d0`; nothing when it is wider (ξ₀ keeps d₀ to both sides) or
/// nothing is across. `robot` in the frame of `clusters` (the scan's obstacles, `avoided` the index of the avoided
/// one) and of `remembered` (points of earlier scans, may be null). Given `way_round` (the unit direction the robot
/// goes round in), a passage whose middle is behind the robot along it by more than half its width is one the robot
/// has come out of, and the next side across is tried: just past a door beside a box, the jamb behind and the wall
/// ahead are nearly as far from the box, and the nearer of the two changes from one scan to the next.
std::optional<NarrowPassage> find_narrow_passage(const Eigen::Vector2d& robot, const laser::PointGroups& clusters,
                                                 std::size_t avoided, const laser::PointGroups* remembered,
                                                 double d0,
                                                 const std::optional<Eigen::Vector2d>& way_round = std::nullopt);

/// Whether `passage` lies ahead of the robot at `robot` going round in the direction `way_round_angle` [rad]: its
/// middle and its far side (across_point) both ahead along it. Beside a wall the passage found may be a diagonal
/// from the wall below the robot back to the end of a box the robot has passed: its middle can be ahead of the
/// robot while the box is behind it.
bool lies_ahead(const Eigen::Vector2d& robot, double way_round_angle, const NarrowPassage& passage);

/// (δ, α, χ = 0) of the robot at `frame_T_robot` on the middle line of `passage`, travelled in the direction
/// closest to `way_round_angle` [rad] (the avoided boundary's tangent in the sense it is gone round).
geometry::PathError passage_middle_error(const geometry::Pose2& frame_T_robot, const NarrowPassage& passage,
                                         double way_round_angle);

}  // namespace vsnav::navigation
