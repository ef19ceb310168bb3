#pragma once

// Random routes (docs/navigation.md, "Routes"): 2–4 rooms 4–6 m deep in a row, joined by doors 0.9–1.2 m wide;
// 3–6 key views on posters on their walls — in each room one on the wall ahead beside the door (the far wall in
// the last room), and in some rooms one more on a side wall, driven to first; 1–3 obstacles per room on the
// straight way to a key view, so that going round one turns the camera off its landmark. The robot starts in the
// first room with the first landmark in view; the next landmark is out of view at a door's key view. Every
// scenario is checked before it is returned (route_scenario_checks). The same seed always gives the same scenario.

#include <cstdint>
#include <string>
#include <vector>

#include "vsnav/sim/indoor_scenarios.hpp"
#include "vsnav/sim/scenario.hpp"

namespace vsnav::sim {

/// A valid random route: it passes validate_scenario and route_scenario_checks, its `mission.route` holds the key
/// views and its navigator section sets `memory.model: known-target` (the posters' sizes are known). Throws
/// InputError for bad options and Error when no draft passes within max_attempts.
Scenario generate_route_scenario(std::uint64_t seed, const IndoorOptions& options = {});

/// The problems that make a route unsuitable (empty when none): the start or a key view closer than
/// radius + min_clearance to anything; a key view's landmark not fully visible from its pose, or the first one
/// not from the start; no way for a disc of radius + min_clearance from the start to the first key view or from
/// one key view to the next (has_free_path, 5 cm grid).
std::vector<std::string> route_scenario_checks(const Scenario& scenario, double min_clearance);

}  // namespace vsnav::sim
