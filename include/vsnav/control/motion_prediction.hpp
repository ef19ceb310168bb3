#pragma once

// Motion prediction (THESIS §4 step 4): simulate the unicycle under a controller over a horizon, with the
// base's velocity and acceleration limits, and report how close it comes to an obstacle.

#include <functional>

#include "vsnav/control/unicycle.hpp"
#include "vsnav/geometry/pose2.hpp"

namespace vsnav::control {

/// The controller of a prediction: the command it would give at a pose.
using PoseController = std::function<geometry::UnicycleVelocity(const geometry::Pose2& world_T_robot)>;
/// The quantity watched by a prediction at a pose (a distance to an obstacle [m]).
using PoseDistance = std::function<double(const geometry::Pose2& world_T_robot)>;

/// Integrates `steps` steps of `dt` from `start`, each the command of `controller` through limit_command
/// (starting from `previous`, the command applied last), and returns the smallest `distance` over the
/// predicted poses after `start` (the start itself excluded). Throws InputError for dt ≤ 0 or steps < 1.
double predict_min_distance(const geometry::Pose2& start, const geometry::UnicycleVelocity& previous,
                            const PoseController& controller, const PoseDistance& distance,
                            const VelocityLimits& limits, double dt, int steps);

}  // namespace vsnav::control
