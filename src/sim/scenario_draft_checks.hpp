#pragma once

// Private to the sim module: what the random scenario generators (scenario_generator.cpp, indoor_scenarios.cpp)
// check of every draft in the same way, and how a kept one gets its poster textures.

#include <string>
#include <vector>

#include "vsnav/error.hpp"
#include "vsnav/sim/camera_renderer.hpp"
#include "vsnav/sim/ground_truth.hpp"
#include "vsnav/sim/scenario.hpp"

namespace vsnav::sim::detail {

/// Adds the problems of the landmark's view: not a poster of the world, not fully visible from the goal or from
/// the start. False when it is not a poster (nothing more about it can be checked).
inline bool landmark_in_view(const Scenario& scenario, std::vector<std::string>& problems) {
  const Poster* poster = scenario.world.find_poster(scenario.mission.landmark);
  if (poster == nullptr) {
    problems.push_back("the landmark '" + scenario.mission.landmark + "' is not a poster of the world");
    return false;
  }
  const geometry::PinholeCamera camera = scenario.sensors.camera.pinhole();
  const SensorMount& mount = scenario.sensors.camera.mount;
  if (!poster_fully_visible(scenario.world, *poster, camera_pose_on_robot(scenario.mission.goal, mount), camera,
                            2.0)) {
    problems.push_back("the landmark is not fully visible from the goal");
  }
  if (!poster_fully_visible(scenario.world, *poster, camera_pose_on_robot(scenario.robot.start, mount), camera,
                            2.0)) {
    problems.push_back("the landmark is not fully visible from the start");
  }
  return true;
}

/// Whether a draft keeps the file rules (validate_scenario; a draft that breaks one is simply redrawn) and `checks`
/// finds no problem in it.
template <typename Checks>
bool passes(const Scenario& scenario, Checks&& checks) {
  try {
    validate_scenario(scenario);
  } catch (const ConfigError&) {
    return false;
  }
  return checks().empty();
}

/// The textures of a kept draft's posters.
inline void make_poster_textures(Scenario& scenario) {
  for (Poster& poster : scenario.world.posters) {
    poster.texture = load_poster_texture(poster.image, poster.width, poster.height, ".", "generated poster");
  }
}

}  // namespace vsnav::sim::detail
