#include "vsnav/control/motion_prediction.hpp"

#include <algorithm>
#include <limits>

#include "vsnav/parameter_checks.hpp"

namespace vsnav::control {

double predict_min_distance(const geometry::Pose2& start, const geometry::UnicycleVelocity& previous,
                            const PoseController& controller, const PoseDistance& distance,
                            const VelocityLimits& limits, double dt, int steps) {
  if (!(dt > 0.0)) {
    throw InputError("prediction step dt must be > 0 (got " + format_number(dt) + ")");
  }
  if (steps < 1) {
    throw InputError("prediction horizon must be >= 1 step (got " + std::to_string(steps) + ")");
  }
  geometry::Pose2 pose = start;
  geometry::UnicycleVelocity applied = previous;
  double smallest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < steps; ++k) {
    applied = limit_command(controller(pose), applied, limits, dt);
    pose = geometry::integrate_unicycle(pose, applied, dt);
    smallest = std::min(smallest, distance(pose));
  }
  return smallest;
}

}  // namespace vsnav::control
