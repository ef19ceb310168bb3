#include "vsnav/control/unicycle.hpp"

#include <algorithm>
#include <cmath>

#include "vsnav/control/control_parameters.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/parameter_checks.hpp"

namespace vsnav::control {

void validate(const VelocityLimits& limits, const std::string& key_path) {
  velocity_limits_parameters().validate(limits, key_path);
}

namespace {

double limit_component(double desired, double previous, double max_speed, double max_step) {
  const double bounded = std::clamp(desired, -max_speed, max_speed);
  return std::clamp(bounded, previous - max_step, previous + max_step);
}

}  // namespace

geometry::UnicycleVelocity limit_command(const geometry::UnicycleVelocity& desired, const geometry::UnicycleVelocity& previous,
                              const VelocityLimits& limits, double dt) {
  validate(limits);
  require_finite_argument(desired.linear, "desired linear velocity");
  require_finite_argument(desired.angular, "desired angular velocity");
  require_finite_argument(dt, "time step");
  if (dt <= 0.0) {
    throw InputError("time step must be > 0 (got " + format_number(dt) + " s)");
  }
  return {limit_component(desired.linear, previous.linear, limits.max_linear_speed, limits.max_linear_acceleration * dt),
          limit_component(desired.angular, previous.angular, limits.max_angular_speed,
                          limits.max_angular_acceleration * dt)};
}

}  // namespace vsnav::control
