#pragma once

// The node's status (std_msgs/String on ~status, and /vsnav/status in bags): one JSON object per message, for
// people (rostopic echo) and programs alike.

#include <string>

#include "vsnav/navigation/tick_report.hpp"

namespace vsnav::ros_adapter {

/// A tick: stamp, state (the mission's), behavior, lambda (λ), target (visible / estimated / absent),
/// visual_error, laser_stale, laser_frozen, the command sent (linear, angular) and note (why the command is zero,
/// or why the mission failed; empty otherwise).
std::string tick_status_json(const navigation::TickReport& tick, const std::string& mission_state,
                             const std::string& note);

/// No tick ran (waiting for data, data stale or missing, mission idle): stamp, state, a zero command and note.
std::string idle_status_json(double stamp, const std::string& state, const std::string& note);

}  // namespace vsnav::ros_adapter
