#pragma once

// Random routes (docs/sim.md, "Random routes"): 2–4 rooms 4–6 m deep in a row, joined by doors 0.9–1.2 m wide;
// 3–6 key views: one before each door, on its axis, looking at a poster beside the door, the goal in front of the
// far wall, and in some rooms one more on a side wall, driven to first (the next landmark is out of view there); 1–3 obstacles per room on the straight way
// between two key views, so that going round one turns the camera off its landmark. The straight way from each
// key view to the next goes through the doors: the obstacles are what the robot must go round. Every scenario is
// checked before it is returned (route_scenario_checks). The same seed always gives the same scenario.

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
/// min_clearance to anything; a key view's landmark not fully visible from its pose, or the first one not from
/// the start within 55° of its normal; a straight way from the start to the first key view, or from one key view
/// to the next, closer than radius + min_clearance to a wall; no way round the obstacles there for a disc of
/// radius + min_clearance (has_free_path, 5 cm grid); no obstacle at all.
std::vector<std::string> route_scenario_checks(const Scenario& scenario, double min_clearance);

}  // namespace vsnav::sim
