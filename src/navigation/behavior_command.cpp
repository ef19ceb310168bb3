#include "vsnav/navigation/behavior_command.hpp"

#include "vsnav/control/avoidance_blending.hpp"

namespace vsnav::navigation {

Command behavior_command(Behavior behavior, const TaskCommands& tasks, const SearchParams& search) {
  switch (behavior) {
    case Behavior::search:
      return {0.0, search.turn_rate};
    case Behavior::goal_driven:
      return tasks.goal;
    case Behavior::avoid:
    case Behavior::estimate:
      return control::blend(tasks.goal_in_blend ? tasks.goal : Command{}, tasks.avoidance, tasks.lambda);
    case Behavior::reacquire:
      return tasks.reacquire;
    case Behavior::recognize:
    case Behavior::stop:
    case Behavior::failed:
    case Behavior::safe_stop:
      return {};
  }
  return {};
}

bool goal_task_drives(Behavior behavior, const TaskCommands& tasks) {
  constexpr double kNegligibleLambda = 0.05;  // [1] the avoidance's share of a blend that leaves the goal task driving
  const bool blended = behavior == Behavior::avoid || behavior == Behavior::estimate;
  return behavior == Behavior::goal_driven || (blended && tasks.goal_in_blend && tasks.lambda < kNegligibleLambda);
}

}  // namespace vsnav::navigation
