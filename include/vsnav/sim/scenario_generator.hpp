#pragma once

// Random scenarios for batch evaluation: a rectangular room, a poster on one of its walls, the goal in front
// of the poster, the start 3–8 m away with the poster in view, and 1–3 obstacles, one of them across the
// straight way so that going round it takes the poster out of the camera's field of view. Every scenario is
// checked before it is returned (scenario_checks); the same seed always gives the same scenario.

#include <cstdint>
#include <string>
#include <vector>

#include "vsnav/sim/scenario.hpp"

namespace vsnav::sim {

struct GeneratorOptions {
  double room_min = 6.0;              //!< [m] shortest side of the room, ≥ 4
  double room_max = 12.0;             //!< [m] longest side of the room, ≥ room_min
  double start_distance_min = 3.0;    //!< [m] from the goal, > 0
  double start_distance_max = 8.0;    //!< [m] from the goal, ≥ start_distance_min
  double goal_distance_min = 2.0;     //!< [m] from the poster's wall to the goal (closer, a 4:3 60° camera cuts the poster), > 0
  double goal_distance_max = 3.0;     //!< [m] ≥ goal_distance_min
  int obstacles_min = 1;              //!< [1] ≥ 1 (the first one blocks the straight way)
  int obstacles_max = 3;              //!< [1] ≥ obstacles_min
  double detour_clearance = 0.25;     //!< [m] gap between robot and obstacle when going round it (the check's d₀)
  /// [m] start and goal at least this far from every surface: the navigator's safety.min_clearance, in [0, 1]
  double min_clearance = 0.10;
  int max_attempts = 500;             //!< [1] rejected drafts before giving up (throws Error)
  bool make_textures = true;          //!< false: leave poster textures empty (checks only, much faster)
  RobotConfig robot;                  //!< radius and limits; start is chosen by the generator
  SensorsConfig sensors;              //!< sensors of the generated scenario

  /// Throws InputError naming the field when a value is out of its range.
  void validate() const;
};

/// A valid random scenario: it passes validate_scenario and scenario_checks. Throws InputError for bad
/// options and Error when no draft passes within max_attempts.
Scenario generate_scenario(std::uint64_t seed, const GeneratorOptions& options = {});

/// The problems that make a scenario unsuitable for an avoidance-with-target-loss trial (empty when none):
/// start or goal not free; the landmark not fully visible from the goal or from the start; no obstacle
/// across the straight way; going round that obstacle on either side never takes the landmark out of the
/// field of view; no collision-free path from start to goal for the robot's radius (has_free_path, 10 cm grid).
std::vector<std::string> scenario_checks(const Scenario& scenario, double detour_clearance = 0.25);

/// Whether a disc of `radius` can move from `from` to `to` without touching a wall or obstacle, searched
/// through the centres of a grid of `cell` [m] over the walls' bounding box, each with a clearance of at least
/// radius + cell / 2, so that the straight moves between them are free too (conservative).
bool has_free_path(const World& world, const Eigen::Vector2d& from, const Eigen::Vector2d& to, double radius,
                   double cell = 0.1);

/// The poses of a robot going round `obstacle` at `clearance` from its footprint, starting where the straight
/// way from `start` to `goal` meets that offset contour, heading along the contour (counter-clockwise when
/// `counter_clockwise`), until its heading is back parallel to the straight way. Empty when the straight way
/// misses the contour. Samples are `step` [m] apart.
std::vector<geometry::Pose2> detour_poses(const Obstacle& obstacle, const Eigen::Vector2d& start,
                                          const Eigen::Vector2d& goal, double clearance, bool counter_clockwise,
                                          double step = 0.02);

}  // namespace vsnav::sim
