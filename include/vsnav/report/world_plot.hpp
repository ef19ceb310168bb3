#pragma once

// Top views of a simulated scenario, to check a world by eye: walls, posters (with the side they face),
// obstacles, the robot's start and goal with its footprint, optionally a camera's field of view and a
// laser scan drawn where it was taken.

#include <filesystem>
#include <optional>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/report/plot.hpp"
#include "vsnav/sim/laser_simulator.hpp"
#include "vsnav/sim/scenario.hpp"

namespace vsnav::report {

/// Dark amber, of no behaviour: a route's key views on the map (draw_world) and its switches (the mission's map).
inline constexpr Color kRouteColor{0.6, 0.4, 0.0};
/// Magenta, in no palette slot of the map (the behaviours, the estimates and the goal's red use all ten): people,
/// walking (draw_world) or stepping in front of the robot (the mission's map).
inline constexpr Color kPersonColor{0.85, 0.1, 0.6};

/// Draws the scenario's floor plan on `axes` (equal aspect, metres).
void draw_world(Axes& axes, const sim::Scenario& scenario);

/// The field of view of the scenario's camera with the robot at `world_T_robot`, as a wedge of `range` [m].
void draw_camera_view_cone(Axes& axes, const sim::Scenario& scenario, const geometry::Pose2& world_T_robot,
                           double range = 3.0);

/// The returns of `scan` taken with the laser at `world_T_laser`, as points in the world frame; beams
/// without a return (±inf) are left out.
void draw_scan(Axes& axes, const sim::SimulatedScan& scan, const geometry::Pose2& world_T_laser);

/// A map of the scenario (and, when given, the camera's field of view at a robot pose) written to `path`
/// (.png, .svg or .pdf).
void save_world_map(const sim::Scenario& scenario, const std::filesystem::path& path,
                    const std::optional<geometry::Pose2>& camera_at = std::nullopt);

/// The map with a scan taken with the robot at `world_T_robot`, written to `path`.
void save_scan_plot(const sim::Scenario& scenario, const sim::SimulatedScan& scan, const geometry::Pose2& world_T_robot,
                    const std::filesystem::path& path);

}  // namespace vsnav::report
