#pragma once

// What is true in the simulated world, for tests and metrics only: never an input of the robot's software
// (DESIGN.md). Where the landmark's corners really are in the image, whether the camera can see the
// landmark at all, and how close the robot is to hitting something.

#include <Eigen/Core>
#include <array>
#include <optional>

#include "vsnav/geometry/pinhole_camera.hpp"
#include "vsnav/sim/camera_renderer.hpp"
#include "vsnav/sim/world.hpp"

namespace vsnav::sim {

/// The pixels of a poster's corners (top-left, top-right, bottom-right, bottom-left, as Poster::corners)
/// through `camera` at `pose`; nothing for a corner behind the camera. Occlusion is not considered.
std::array<std::optional<Eigen::Vector2d>, 4> poster_corners_in_image(const Poster& poster, const LevelCameraPose& pose,
                                                                      const geometry::PinholeCamera& camera);

/// Whether the whole poster is in the image, `margin_px` inside its border, with a clear line of sight
/// from the camera to its corners and centre (no wall or obstacle in between).
bool poster_fully_visible(const World& world, const Poster& poster, const LevelCameraPose& pose,
                          const geometry::PinholeCamera& camera, double margin_px = 0.0);

/// Whether no part of the poster lies inside the camera's horizontal field of view (complete loss of the
/// target from the field of view, THESIS §7). Occlusion is not considered.
bool poster_out_of_view(const Poster& poster, const LevelCameraPose& pose, const geometry::PinholeCamera& camera);

/// Clearance [m] of a circular robot of `radius` at `position`: the distance from its footprint to the
/// nearest wall or obstacle; ≤ 0 means a collision.
double robot_clearance(const World& world, const Eigen::Vector2d& position, double radius);

}  // namespace vsnav::sim
