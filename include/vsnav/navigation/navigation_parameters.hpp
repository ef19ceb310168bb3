#pragma once

// The navigator's parameters, bound once (vsnav/parameter_table.hpp): the navigation module's own (the target
// memory's, the behaviour machine's timeouts, stereo motion's plausibility checks, the safety and avoidance
// settings) and, under their sections, the laser, control and vision modules' tables. YAML (`navigator:`,
// `--config FILE`), `--set`, validation, error key paths, `vsnav config` and the docs' tables all read it.

#include "vsnav/navigation/behavior_machine.hpp"
#include "vsnav/navigation/motion_estimate.hpp"
#include "vsnav/navigation/navigator_config.hpp"
#include "vsnav/navigation/route_progress.hpp"
#include "vsnav/navigation/route_teacher.hpp"
#include "vsnav/navigation/target_memory.hpp"
#include "vsnav/parameter_table.hpp"

namespace vsnav::navigation {

const ParameterTable<TargetMemoryParams>& target_memory_parameters();
const ParameterTable<BehaviorParams>& behavior_parameters();
/// A route's repeat: the pass tolerance at intermediate key views and the command's blend across a switch.
const ParameterTable<RouteParams>& route_parameters();
/// Teaching a route: when the drive's images give key views.
const ParameterTable<TeachParams>& teach_parameters();
/// The stereo visual odometry's (vision) and the plausibility checks of its steps.
const ParameterTable<StereoMotionParams>& stereo_motion_parameters();
/// Every key of the `navigator:` section; its rules are the checks across sections (the footprint inside ξ₀, a
/// known law, spherical features with a spherical law).
const ParameterTable<NavigatorConfig>& navigator_parameters();

}  // namespace vsnav::navigation
