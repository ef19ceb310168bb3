#include "vsnav/navigation/route_progress.hpp"

#include <algorithm>

#include "vsnav/navigation/navigation_parameters.hpp"

namespace vsnav::navigation {

void validate(const RouteParams& params, const std::string& key_path) {
  route_parameters().validate(params, key_path);
}

RouteProgress::RouteProgress(const Route& route, const RouteParams& params) : params_(params) {
  validate(route);
  validate(params_);
  for (const KeyView& key : route.key_views) {
    previous_T_keys_.push_back(key.previous_T_key);
  }
}

bool RouteProgress::update(double stamp, const std::optional<geometry::Pose2>& key_T_robot,
                           const geometry::Pose2& odom_T_robot, const Command& sent, bool docked) {
  if (on_last_leg() || !key_T_robot) {
    return false;
  }
  const bool passed =
      params_.dock_at_each_key ? docked : key_T_robot->translation().norm() < params_.pass_tolerance;
  if (!passed) {
    return false;
  }
  // The next key view from the robot: back to the key view passed, then the taught step to the next one.
  ++leg_;
  odom_T_key_ = odom_T_robot * key_T_robot->inverse() * previous_T_keys_[leg_];
  switch_stamp_ = stamp;
  at_switch_ = sent;
  return true;
}

Command RouteProgress::passing_command(const Command& command, const geometry::Pose2& key_T_robot) const {
  if (on_last_leg() || params_.dock_at_each_key) {
    return command;
  }
  const Eigen::Vector2d key = key_T_robot.inverse().translation();  // the key view from the robot
  const double cos_bearing = key.norm() > 0.0 ? key.x() / key.norm() : 1.0;
  return {std::max(command.linear, params_.pass_speed * 0.5 * (1.0 + cos_bearing)), command.angular};
}

Command RouteProgress::blend(double stamp, const Command& command) const {
  if (!switch_stamp_) {
    return command;
  }
  const double faded = std::clamp((stamp - *switch_stamp_) / params_.blend_time, 0.0, 1.0);  // 0 at the switch
  return {(1.0 - faded) * at_switch_.linear + faded * command.linear,
          (1.0 - faded) * at_switch_.angular + faded * command.angular};
}

}  // namespace vsnav::navigation
