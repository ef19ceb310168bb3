#include "vsnav/control/heading_controller.hpp"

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
  return {finished ? 0.0 : -params.gain * bearing, bearing, finished};  // eqs. 3.27, 3.29
}

}  // namespace vsnav::control
