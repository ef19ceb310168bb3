#include "vsnav_ros/status_json.hpp"

#include <nlohmann/json.hpp>

namespace vsnav::ros_adapter {

std::string tick_status_json(const navigation::TickReport& tick, const std::string& mission_state,
                             const std::string& note) {
  const nlohmann::json status = {
      {"stamp", tick.stamp},
      {"state", mission_state},
      {"behavior", navigation::to_string(tick.behavior)},
      {"lambda", tick.lambda},
      {"target", navigation::to_string(tick.target)},
      {"leg", tick.leg},
      {"visual_error", tick.visual_error},
      {"laser_stale", tick.laser_stale},
      {"laser_frozen", tick.laser_frozen},
      {"linear", tick.command.linear},
      {"angular", tick.command.angular},
      {"note", note},
  };
  return status.dump();
}

std::string idle_status_json(double stamp, const std::string& state, const std::string& note) {
  const nlohmann::json status = {{"stamp", stamp}, {"state", state}, {"linear", 0.0}, {"angular", 0.0}, {"note", note}};
  return status.dump();
}

}  // namespace vsnav::ros_adapter
