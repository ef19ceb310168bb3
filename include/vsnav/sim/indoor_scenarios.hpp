#pragma once

// Random indoor scenarios, beyond the thesis's one room: a corridor 1.5–2.5 m wide with posts and furniture along
// its walls; two rooms joined by a doorway 0.9–1.2 m wide, sometimes with an obstacle just behind it; an office
// whose desks stand 0.6–1.0 m apart. The poster hangs on the far wall with the goal 2–3 m in front of it, and the
// robot starts with the poster in view. Every scenario is checked before it is returned (indoor_scenario_checks):
// the robot, with `min_clearance` round it, has a way from the start to the goal. The same seed and layout always
// give the same scenario.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "vsnav/sim/scenario.hpp"

namespace vsnav::sim {

enum class IndoorLayout {
  corridor,  //!< "corridor"
  doorway,   //!< "doorway"
  office,    //!< "office"
};

std::string_view to_string(IndoorLayout layout);
/// Throws InputError naming the layouts for an unknown name.
IndoorLayout indoor_layout_from_name(std::string_view name);
/// Every layout's name, in declaration order.
std::vector<std::string> indoor_layout_names();

struct IndoorOptions {
  /// [m] the margin the navigator keeps (safety.min_clearance): start and goal stand this far from everything, and
  /// the way between them is wide enough for the robot with it on both sides, ≥ 0
  double min_clearance = 0.10;
  int max_attempts = 500;     //!< [1] rejected drafts before giving up (throws Error), ≥ 1
  bool make_textures = true;  //!< false: leave poster textures empty (checks only, much faster)
  RobotConfig robot;          //!< radius and limits; start is chosen by the generator
  SensorsConfig sensors;      //!< sensors of the generated scenario

  /// Throws InputError naming the field when a value is out of its range.
  void validate() const;
};

/// A valid random indoor scenario of `layout`: it passes validate_scenario and indoor_scenario_checks. Throws
/// InputError for bad options and Error when no draft passes within max_attempts.
Scenario generate_indoor_scenario(std::uint64_t seed, IndoorLayout layout, const IndoorOptions& options = {});

/// The random scenario `seed` of `layout`: "room" is generate_scenario's (the thesis's kind: one room, obstacles
/// in the way), "route" generate_route_scenario's (route_scenarios.hpp: a route of key views across rooms),
/// "people" generate_people_scenario's (people_scenarios.hpp: the room of that seed with people walking), the
/// others generate_indoor_scenario's. Throws InputError naming the layouts for an unknown one.
Scenario generate_random_scenario(std::uint64_t seed, std::string_view layout = "room");
/// "room", every indoor layout's name, "route" and "people".
std::vector<std::string> random_layout_names();
/// The names of random_layout_names for a message: "room, corridor, … or people".
std::string random_layout_list();

/// The problems that make an indoor scenario unsuitable (empty when none): start or goal closer than
/// radius + min_clearance to anything; the landmark not fully visible from the goal or from the start; no way from
/// start to goal for a disc of radius + min_clearance (has_free_path, 5 cm grid).
std::vector<std::string> indoor_scenario_checks(const Scenario& scenario, double min_clearance);

}  // namespace vsnav::sim
