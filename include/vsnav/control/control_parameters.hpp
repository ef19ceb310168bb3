#pragma once

// The control module's parameters, bound once (vsnav/parameter_table.hpp): the servo laws', the switching
// scheme's, the re-acquisition turn's, the avoidance envelopes and laws', and the base's limits. The navigator
// takes them under its sections (`servo.*`, `heading.*`, `avoidance.*`, `robot.limits.*`).

#include "vsnav/control/avoidance_blending.hpp"
#include "vsnav/control/final_approach.hpp"
#include "vsnav/control/heading_controller.hpp"
#include "vsnav/control/obstacle_envelope.hpp"
#include "vsnav/control/path_following.hpp"
#include "vsnav/control/potential_field.hpp"
#include "vsnav/control/servo_law.hpp"
#include "vsnav/control/spherical_switching.hpp"
#include "vsnav/control/unicycle.hpp"
#include "vsnav/parameter_table.hpp"

namespace vsnav::control {

const ParameterTable<VelocityLimits>& velocity_limits_parameters();
/// The laws' shared parameters, the goal-reaching law's (`goal.*`) and the spherical laws' (`spherical.*`).
const ParameterTable<ServoLawParams>& servo_law_parameters();
const ParameterTable<SphericalSwitchingParams>& spherical_switching_parameters();
/// The goal-reaching law's final approach (navigator: `servo.final_approach.*`).
const ParameterTable<FinalApproachParams>& final_approach_parameters();
const ParameterTable<HeadingControllerParams>& heading_controller_parameters();
/// d₀ and d₊ (`d0`, `d_plus`; d₊ > d₀ is validate()'s).
const ParameterTable<AvoidanceEnvelopes>& avoidance_envelope_parameters();
/// k of eq. 2.11 (`k`).
const ParameterTable<PathFollowingGains>& path_following_parameters();
const ParameterTable<PotentialFieldGains>& potential_field_parameters();

std::string_view to_string(SwitchingMode mode);

}  // namespace vsnav::control
