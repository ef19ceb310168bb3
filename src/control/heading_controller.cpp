#include "vsnav/control/heading_controller.hpp"

#include <algorithm>
#include <cmath>

#include "vsnav/control/control_parameters.hpp"
#include "vsnav/error.hpp"

namespace vsnav::control {

void validate(const HeadingControllerParams& params, const std::string& key_path) {
  heading_controller_parameters().validate(params, key_path);
}

HeadingCommand heading_command(const Eigen::Vector3d& cam_target_centre, const HeadingControllerParams& params) {
  validate(params);
  if (!cam_target_centre.allFinite() || (cam_target_centre.x() == 0.0 && cam_target_centre.z() == 0.0)) {
    throw InputError("target centre must be finite and off the camera's vertical axis");
  }
  const double bearing = std::atan2(cam_target_centre.x(), cam_target_centre.z());  // eq. 3.28
  const bool in_front = cam_target_centre.z() > 0.0;
  const bool finished = in_front && std::abs(cam_target_centre.x() / cam_target_centre.z()) < params.termination_threshold;
  if (finished) {
    return {0.0, 0.0, bearing, true};
  }
  // Driving at υ towards a target r away turns its bearing by up to υ/r · Δθ per second: υ ≤ λ_h r / 2 leaves the
  // turn at least half of its rate of convergence.
  const double range = std::hypot(cam_target_centre.x(), cam_target_centre.z());
  const double linear = std::min(params.forward_speed * 0.5 * (1.0 + std::cos(bearing)), 0.5 * params.gain * range);
  return {linear, -params.gain * bearing, bearing, false};  // eqs. 3.27, 3.29
}

}  // namespace vsnav::control
