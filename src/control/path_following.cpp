#include "vsnav/control/path_following.hpp"

#include <cmath>

#include "vsnav/control/control_parameters.hpp"

namespace vsnav::control {

void validate(const PathFollowingGains& gains, const std::string& key_path) {
  path_following_parameters().validate(gains, key_path);
}

double path_following_omega(double linear_velocity, const geometry::PathError& error, const PathFollowingGains& gains) {
  validate(gains);
  const double k = gains.k;
  const double alpha = error.heading_error;
  // eq. 2.11
  return -linear_velocity *
         (k * error.lateral_distance + alpha + 2.0 * k * std::sin(alpha) - error.curvature * std::cos(alpha));
}

}  // namespace vsnav::control
