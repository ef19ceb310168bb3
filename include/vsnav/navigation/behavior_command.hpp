#pragma once

// What the robot is asked to do in each behaviour (THESIS §7): the goal task alone, the goal and avoidance tasks
// blended by λ (eq. 2.12), the re-acquisition turn (or arc), the search turn, or nothing.

#include "vsnav/navigation/navigator_config.hpp"
#include "vsnav/navigation/sensor_frame.hpp"
#include "vsnav/navigation/tick_report.hpp"

namespace vsnav::navigation {

/// The tasks' commands on this tick.
struct TaskCommands {
  Command goal;            //!< q̇_go
  Command avoidance;       //!< q̇_co
  double lambda = 0.0;     //!< [1] λ
  Command reacquire;       //!< (υ_h, ω_h) of the turn towards the estimated target (eqs. 3.27–3.29)
  /// The goal task takes part in the blend: the target is visible, or the virtual one may be servoed on (the
  /// no-loss-handling method goes round on the avoidance alone).
  bool goal_in_blend = true;
};

Command behavior_command(Behavior behavior, const TaskCommands& tasks, const SearchParams& search);

/// Whether the goal task's command is (nearly all of) what `behavior` asks for: goal-driven, or a blend whose λ is
/// under 0.05 with the goal task in it.
bool goal_task_drives(Behavior behavior, const TaskCommands& tasks);

}  // namespace vsnav::navigation
