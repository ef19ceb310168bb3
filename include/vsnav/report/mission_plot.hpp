#pragma once

// The plots of a mission (`vsnav run`): map.png / map.svg, the top view of the world with the true path
// coloured by behaviour, the navigator's own estimate of it, and at each change of behaviour the obstacle
// boundaries it modelled and where it believed the goal was (its virtual target), and any person who stepped in
// the way with when they stood there; timeseries.png, the command (υ, ω), the blending
// weight λ, the visual error and the behaviour against time.

#include <filesystem>
#include <span>
#include <string>

#include "vsnav/report/mission_record.hpp"
#include "vsnav/report/plot.hpp"
#include "vsnav/sim/scenario.hpp"

namespace vsnav::report {

/// The colour of the path while behaviour `name` runs: one per name, in the order the names first appear in
/// `ticks` (orange is kept for the estimates: B-splines and the estimated goal).
Color behavior_color(std::span<const MissionTick> ticks, const std::string& name);

/// Draws the world, the paths, the snapshots, the people who stood in the way and the tracked moving obstacles on
/// `axes`.
void draw_mission(Axes& axes, const sim::Scenario& scenario, std::span<const MissionTick> ticks,
                  std::span<const MissionSnapshot> snapshots, std::span<const PersonOnMap> people = {},
                  std::span<const TrackPath> tracks = {});

/// The map (format by extension: .png, .svg, .pdf); throws InputError when it cannot be written.
void save_mission_map(const sim::Scenario& scenario, std::span<const MissionTick> ticks,
                      std::span<const MissionSnapshot> snapshots, const std::filesystem::path& path,
                      std::span<const PersonOnMap> people = {}, std::span<const TrackPath> tracks = {});

/// "person 20.0–26.0 s", or "person from 20.0 s" for one still there at the end: their legend entry.
std::string person_label(const PersonOnMap& person);

/// υ, ω, λ, visual error (on the tracked target, and on the virtual one while it is estimated) and behaviour
/// against time, one panel each.
void save_mission_timeseries(std::span<const MissionTick> ticks, const std::filesystem::path& path);

}  // namespace vsnav::report
