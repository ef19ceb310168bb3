#pragma once

// Random rooms with people walking (docs/sim.md, "People walking"; issue #23): the room of generate_scenario for the
// same seed, and 0–3 people at 0.5–1.4 m/s on the robot's straight way to the goal — crossing it when the robot
// gets there (some stopping on it for a while), coming towards the robot along it then turning off, or walking
// alongside it — each clear of the walls and obstacles (validate_scenario) and of the start and the goal, and
// standing where its walk ends (where it stays) 0.8 m or more from every wall, obstacle and other person. Most look
// where they walk (Walker::attentive); some do not, and walk into the robot if it stands in their way. The same
// seed always gives the same scenario.

#include <cstdint>
#include <string_view>
#include <vector>

#include "vsnav/sim/scenario.hpp"

namespace vsnav::sim {

/// How a person's path meets the robot's straight way from the start to the goal.
enum class WalkerCourse { across, towards, alongside };

std::string_view to_string(WalkerCourse course);

struct PeopleOptions {
  int people_min = 0;          //!< [1] ≥ 0
  int people_max = 3;          //!< [1] ≥ people_min
  double speed_min = 0.5;      //!< [m/s] > 0
  double speed_max = 1.4;      //!< [m/s] ≥ speed_min, ≤ 3
  /// [m/s] the robot's speed the meetings are timed for (the navigator's goal-reaching speed), > 0
  double robot_speed = 0.3;
  double keep_off = 0.8;       //!< [m] from the start and the goal to each person's waypoints, ≥ 0
  int attempts_per_person = 50;  //!< [1] drawn paths before a person is left out, ≥ 1
  double distracted_share = 0.2;  //!< [1] of the people, who do not look where they walk, in [0, 1]

  /// Throws InputError naming the field when a value is out of its range.
  void validate() const;
};

/// generate_scenario(seed) with people walking (World::people), its navigator section setting
/// `tracking: {enabled: true}`. Throws InputError for bad options.
Scenario generate_people_scenario(std::uint64_t seed, const PeopleOptions& options = {});

/// How `walker` meets the robot's straight way from `scenario.robot.start` to `scenario.mission.goal`, by the
/// direction of its first leg: within 60° of the way's, alongside; within 60° of the opposite, towards; otherwise
/// (or standing) across.
WalkerCourse course_of(const Walker& walker, const Scenario& scenario);

}  // namespace vsnav::sim
