#include "vsnav/navigation/tick_report.hpp"

namespace vsnav::navigation {

std::string_view to_string(Behavior behavior) {
  switch (behavior) {
    case Behavior::recognize:
      return "recognize";
    case Behavior::search:
      return "search";
    case Behavior::goal_driven:
      return "goal-driven";
    case Behavior::avoid:
      return "avoid";
    case Behavior::estimate:
      return "estimate";
    case Behavior::reacquire:
      return "re-acquire";
    case Behavior::stop:
      return "stop";
    case Behavior::failed:
      return "failed";
    case Behavior::safe_stop:
      return "safe-stop";
  }
  return "unknown";
}

std::string_view to_string(TargetState state) {
  switch (state) {
    case TargetState::visible:
      return "visible";
    case TargetState::estimated:
      return "estimated";
    case TargetState::absent:
      return "absent";
  }
  return "unknown";
}

std::string_view laser_stop_reason(const TickReport& tick) {
  if (tick.laser_frozen) {
    return "laser frozen: its last safety.frozen_scans scans had the same ranges bit for bit while the robot moved "
           "(a hung driver republishing one scan with new stamps)";
  }
  if (tick.laser_stale) {
    return "laser stale: no scan newer than safety.laser_timeout";
  }
  return "";
}

}  // namespace vsnav::navigation
