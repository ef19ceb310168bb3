#pragma once

// The rooms the stereo odometry tests and benchmarks drive through: the thesis experiment's room
// (scenarios/thesis_experiment.yaml) with a stereo camera, bare or furnished with posters on every wall.

#include <string>

#include "vsnav/sim/scenario.hpp"

namespace vsnav::testutil {

enum class RoomFurniture {
  none,     //!< the poster only: smooth walls, few corners away from the far wall
  box,      //!< the thesis experiment's box on the way
  posters,  //!< posters on every wall, as pictures, shelves and doors texture a real room at all depths
};

/// The room with the robot at (1, 0), heading 0, and a 0.12 m stereo pair.
inline sim::Scenario stereo_room(RoomFurniture furniture = RoomFurniture::none) {
  std::string yaml = R"(
name: stereo_room
world:
  wall_height: 2.5
  walls:
    - [[7.0, 1.9], [7.0, 3.5], [0.0, 3.5], [0.0, -2.5], [7.0, -2.5], [7.0, 1.0]]
    - [[7.0, 1.0], [8.5, 1.0], [8.5, 1.9], [7.0, 1.9]]
  posters:
    - {id: goal, image: procedural:7, size: [0.558, 0.735], center: [7.0, 0.3, 1.2], facing_deg: 180}
)";
  if (furniture == RoomFurniture::posters) {
    yaml += R"(    - {id: right_near, image: procedural:11, size: [1.2, 0.9], center: [2.5, -2.5, 1.1], facing_deg: 90}
    - {id: right_far, image: procedural:12, size: [1.2, 0.9], center: [5.0, -2.5, 1.1], facing_deg: 90}
    - {id: left_near, image: procedural:13, size: [1.2, 0.9], center: [2.5, 3.5, 1.1], facing_deg: -90}
    - {id: left_far, image: procedural:14, size: [1.2, 0.9], center: [5.0, 3.5, 1.1], facing_deg: -90}
    - {id: far_right, image: procedural:15, size: [1.2, 0.9], center: [7.0, -1.5, 1.1], facing_deg: 180}
    - {id: far_left, image: procedural:16, size: [1.0, 0.9], center: [7.0, 2.7, 1.1], facing_deg: 180}
)";
  }
  if (furniture == RoomFurniture::box) {
    yaml += R"(  obstacles:
    - box: {center: [3.6, 0.1], size: [0.5, 0.8], yaw_deg: 0, height: 0.5}
)";
  }
  yaml += R"(robot: {start: {x: 1.0, y: 0.0, heading_deg: 0}}
sensors: {stereo: {baseline: 0.12}}
mission: {landmark: goal, goal: {x: 5.2, y: 0.3, heading_deg: 0}}
)";
  return sim::parse_scenario(yaml, ".");
}

}  // namespace vsnav::testutil
