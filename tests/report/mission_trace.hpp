#pragma once

// A mission trace built by hand for the writers' tests, every number visible: the robot recognises the target
// standing still for 1 s (it is first seen at t = 0.5 s), drives along y = 0 at 0.2 m/s, goes round an obstacle with the target out of sight
// from t = 3 s to t = 5 s (estimated), re-acquires it, and stops at t = 8 s. Ticks every 0.1 s.

#include <cmath>
#include <string>
#include <vector>

#include "vsnav/report/mission_record.hpp"

namespace vsnav::report::testtrace {

inline std::string behavior_at(double t) {
  if (t < 1.0 - 1e-9) {
    return "recognition";
  }
  if (t < 3.0 - 1e-9) {
    return "goal-driven";
  }
  if (t < 5.0 - 1e-9) {
    return "avoidance";
  }
  if (t < 5.5 - 1e-9) {
    return "reacquisition";
  }
  if (t < 8.0 - 1e-9) {
    return "goal-driven";
  }
  return "stop";
}

inline std::vector<MissionTick> mission_ticks() {
  std::vector<MissionTick> ticks;
  double x = 0.0;
  for (int i = 0; i <= 80; ++i) {
    MissionTick tick;
    tick.t = 0.1 * i;
    tick.behavior = behavior_at(tick.t);
    const bool moving = tick.behavior != "recognition" && tick.behavior != "stop";
    tick.world_T_robot = {x, 0.0, 0.0};
    tick.world_T_robot_estimated = {1.01 * x, 0.002 * x, 0.0};
    tick.v = moving ? 0.2 : 0.0;
    tick.omega = tick.behavior == "avoidance" ? 0.1 : 0.0;
    tick.lambda = tick.behavior == "avoidance" ? 1.0 : 0.0;
    const bool out_of_sight = tick.t > 3.0 - 1e-9 && tick.t < 5.0 - 1e-9;
    const bool not_yet_seen = tick.t < 0.5 - 1e-9;
    tick.target = not_yet_seen ? TargetState::unseen : out_of_sight ? TargetState::estimated : TargetState::tracked;
    tick.visual_error_px = not_yet_seen ? std::nan("") : out_of_sight ? 150.0 : 40.0 - 4.0 * tick.t;
    tick.clearance = 1.0 - 0.05 * std::abs(tick.t - 4.0);
    ticks.push_back(tick);
    x += tick.v * 0.1;
  }
  return ticks;
}

}  // namespace vsnav::report::testtrace
