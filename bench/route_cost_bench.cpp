// The per-tick cost of repeating a route against single missions (issue #22), wall time per tick, rendering
// included (the real-time factor's denominator), in the same run. Two baselines: each route's world with one
// mission to its last key view (the same world renders at the same cost, but that landmark is often out of view
// from the start, and a target never seen is looked for in every image); and single missions of the doorway
// layout (two rooms and a door, the target in view from the start), as many runs as the routes have.
//
//   vsnav_route_cost_bench [SCENARIO.yaml ...]   (default: scenarios/route_two_rooms.yaml and random routes 0–4)

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "vsnav/experiments/mission.hpp"
#include "vsnav/sim/indoor_scenarios.hpp"
#include "vsnav/sim/route_scenarios.hpp"
#include "vsnav/sim/scenario.hpp"

namespace {

struct Cost {
  double wall_s = 0.0;
  int ticks = 0;
  int successes = 0;
  int runs = 0;
  double per_tick_ms() const { return ticks > 0 ? 1e3 * wall_s / ticks : 0.0; }
};

void add_run(const vsnav::sim::Scenario& scenario, std::uint64_t seed, Cost& cost) {
  const vsnav::experiments::MissionOutcome outcome =
      vsnav::experiments::run_mission(scenario, seed, vsnav::experiments::navigator_config_for(scenario));
  cost.wall_s += outcome.wall_time_s;
  cost.ticks += outcome.ticks;
  cost.runs += 1;
  cost.successes += outcome.result == vsnav::experiments::MissionResult::success ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::vector<vsnav::sim::Scenario> scenarios;
    if (argc > 1) {
      for (int i = 1; i < argc; ++i) {
        scenarios.push_back(vsnav::sim::load_scenario(argv[i]));
      }
    } else {
      scenarios.push_back(vsnav::sim::load_scenario(VSNAV_SCENARIOS_DIR "/route_two_rooms.yaml"));
      for (std::uint64_t seed = 0; seed < 5; ++seed) {
        scenarios.push_back(vsnav::sim::generate_route_scenario(seed));
      }
    }
    Cost route;
    Cost single;
    Cost doorway;
    std::uint64_t doorway_seed = 0;
    for (const vsnav::sim::Scenario& scenario : scenarios) {
      if (scenario.mission.route.empty()) {
        std::fprintf(stderr, "%s: not a route (no mission.route)\n", scenario.name.c_str());
        return 2;
      }
      vsnav::sim::Scenario to_the_goal = scenario;  // the same world, one mission to the last key view
      to_the_goal.mission.route.clear();
      for (std::uint64_t seed = 1; seed <= 2; ++seed) {
        add_run(scenario, seed, route);
        add_run(to_the_goal, seed, single);
        add_run(vsnav::sim::generate_indoor_scenario(doorway_seed++, vsnav::sim::IndoorLayout::doorway), seed, doorway);
        std::printf("%s seed %llu: route %.2f ms/tick, to its last key view %.2f, doorway %.2f (so far)\n",
                    scenario.name.c_str(), static_cast<unsigned long long>(seed), route.per_tick_ms(),
                    single.per_tick_ms(), doorway.per_tick_ms());
      }
    }
    std::printf("route: %d of %d succeeded, %d ticks, %.2f ms per tick\n", route.successes, route.runs, route.ticks,
                route.per_tick_ms());
    std::printf("single mission to the last key view: %d of %d succeeded, %d ticks, %.2f ms per tick\n",
                single.successes, single.runs, single.ticks, single.per_tick_ms());
    std::printf("doorway single missions: %d of %d succeeded, %d ticks, %.2f ms per tick\n", doorway.successes,
                doorway.runs, doorway.ticks, doorway.per_tick_ms());
    for (const auto& [name, baseline] :
         {std::pair{"single to the last key view", single}, std::pair{"doorway", doorway}}) {
      const double ratio = baseline.per_tick_ms() > 0.0 ? route.per_tick_ms() / baseline.per_tick_ms() : 0.0;
      std::printf("ratio route/%s per-tick cost: %.2f (%s, target <= 1)\n", name, ratio,
                  ratio <= 1.0 ? "PASS" : "FAIL");
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vsnav_route_cost_bench: %s\n", e.what());
    return 2;
  }
}
