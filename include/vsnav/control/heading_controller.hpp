#pragma once

// The re-acquisition controller of THESIS §7 (eqs. 3.27–3.29): after an avoidance the robot turns on the
// spot towards the (estimated, possibly virtual) target until the target's centre is near the optical axis; with
// forward_speed > 0 it drives an arc instead of standing while it turns, tighter the farther the target is behind.

#include <Eigen/Core>
#include <string>

namespace vsnav::control {

struct HeadingControllerParams {
  double gain = 0.5;                 //!< λ_h [1/s] of ω_h = −λ_h Δθ, > 0
  double termination_threshold = 0.02;  //!< thr_HC [1] bound on |x_mc| (normalized image, ≈ 1.1°) that ends the turn, > 0
  double forward_speed = 0.0;  //!< [m/s] υ_h ≤ this · (1 + cos Δθ) / 2: the turn as an arc, ≥ 0
};

/// Throws ConfigError naming the first field out of its range; `key_path` prefixes the names.
void validate(const HeadingControllerParams& params, const std::string& key_path = "heading_controller");

struct HeadingCommand {
  double linear = 0.0;   //!< υ_h [m/s], 0 on the spot and for a target right behind
  double angular = 0.0;  //!< ω_h [rad/s], > 0 counter-clockwise
  double bearing = 0.0;  //!< Δθ [rad] from the optical axis to the target's centre, > 0 to the right
  bool finished = false; //!< |x_mc| < thr_HC: the target is in front, the turn is over (ω_h = 0 then)
};

/// ω_h = −λ_h Δθ with Δθ = atan2(X, Z), the bearing of the target's mass centre `cam_target_centre` given in
/// the optical frame of a level camera (x right, z forward). A target to the right (Δθ > 0) turns the robot
/// clockwise (ω < 0), towards it. Behind the camera (Z ≤ 0, a virtual target) Δθ is still defined and the
/// turn is never finished. For a centre seen in the image at normalized (x_mc, y_mc), pass (x_mc, y_mc, 1):
/// Δθ = atan(x_mc). Beyond the thesis the turn may drive forward, on an arc (0 only for a target right behind):
/// υ_h = forward_speed · (1 + cos Δθ) / 2, at most λ_h r / 2 for a centre r = ‖(X, Z)‖ away, so that the bearing
/// still converges. Throws InputError for the zero vector or a non-finite value.
HeadingCommand heading_command(const Eigen::Vector3d& cam_target_centre, const HeadingControllerParams& params);

}  // namespace vsnav::control
