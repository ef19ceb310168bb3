#include "vsnav/navigation/goal_occupancy.hpp"

#include "vsnav/parameter_checks.hpp"

namespace vsnav::navigation {

GoalOccupancy::GoalOccupancy(const NavigatorConfig& config)
    : reach_(config.robot.radius + config.safety.margin.min_clearance), wait_limit_(config.tracking.goal_wait) {}

void GoalOccupancy::update(double stamp, const ObstacleView& view, const geometry::Pose2& odom_T_robot,
                           const std::optional<geometry::Pose2>& goal_T_robot, bool docking) {
  const laser::Track* on_goal = nullptr;
  if (view.tracks && goal_T_robot && docking) {
    const Eigen::Vector2d goal = odom_T_robot * goal_T_robot->inverse().translation();
    if ((goal - odom_T_robot.translation()).norm() < kNearGoal) {
      for (const laser::Track& track : *view.tracks) {
        if (track.confirmed && (track.filter.position() - goal).norm() - track.radius < reach_) {
          on_goal = &track;
          break;
        }
      }
    }
  }
  if (!on_goal) {
    since_.reset();
    return;
  }
  if (!since_) {
    since_ = stamp;
  }
  occupant_ = on_goal->id;
}

std::optional<std::string> GoalOccupancy::failure(double stamp) const {
  if (!since_ || stamp - *since_ <= wait_limit_) {
    return std::nullopt;
  }
  return "the goal is occupied: someone or something (tracked obstacle " + std::to_string(occupant_) +
         ") stood on it for more than " + format_number(wait_limit_) + " s (tracking.goal_wait)";
}

}  // namespace vsnav::navigation
