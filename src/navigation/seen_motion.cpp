#include "vsnav/navigation/seen_motion.hpp"

#include <array>
#include <cmath>

#include "vsnav/geometry/angle.hpp"

namespace vsnav::navigation {

namespace {

// [rad] where the leading edge is sampled, about the direction of travel.
constexpr std::array<double, 5> kEdgeAngles{-geometry::pi / 3, -geometry::pi / 6, 0.0, geometry::pi / 6,
                                            geometry::pi / 3};

// The leading edge of the disk of `radius` at `pose`, travelling forward (`linear` > 0) or back.
std::array<Eigen::Vector2d, kEdgeAngles.size()> leading_edge(double linear, double radius, const geometry::Pose2& pose) {
  const double travel = linear > 0.0 ? pose.theta : pose.theta + geometry::pi;
  std::array<Eigen::Vector2d, kEdgeAngles.size()> edge;
  for (std::size_t i = 0; i < kEdgeAngles.size(); ++i) {
    edge[i] = pose.translation() +
              radius * Eigen::Vector2d(std::cos(travel + kEdgeAngles[i]), std::sin(travel + kEdgeAngles[i]));
  }
  return edge;
}

}  // namespace

bool leading_edge_unseen(double linear, double radius, const geometry::Pose2& odom_T_robot,
                         const laser::SeenSpace& seen) {
  if (linear == 0.0) {
    return false;
  }
  for (const Eigen::Vector2d& point : leading_edge(linear, radius, odom_T_robot)) {
    if (!seen.seen(point)) {
      return true;
    }
  }
  return false;
}

bool sweeps_unseen_space(const geometry::UnicycleVelocity& command, double radius, const geometry::Pose2& odom_T_robot,
                         const laser::SeenSpace& seen, double horizon, double step) {
  // The leading edge already outside seen space: the least motion that way is blind (the sampled edge points
  // further on may lie just inside a view's sweep while the edge straddles its border).
  if (leading_edge_unseen(command.linear, radius, odom_T_robot, seen)) {
    return true;
  }
  const Eigen::Vector2d here = odom_T_robot.translation();
  for (double t = step; t <= horizon + 1e-9; t += step) {
    const geometry::Pose2 pose = geometry::integrate_unicycle(odom_T_robot, command, t);
    for (const Eigen::Vector2d& point : leading_edge(command.linear, radius, pose)) {
      if ((point - here).norm() > radius && !seen.seen(point)) {
        return true;
      }
    }
  }
  return false;
}

}  // namespace vsnav::navigation
