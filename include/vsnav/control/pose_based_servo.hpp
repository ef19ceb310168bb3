#pragma once

// Position-based servoing in its heading form (THESIS §6): the PBVS camera twist υ_c = −λ Rᵀt,
// ω_c = −λ θu (s = (t, θu) of the current camera in the desired frame) projected on what the unicycle can
// do, (υ, ω) = J⁺ v_c. For a level camera this is ω = −λ Δθ (the heading error) with υ closing the
// distance along the optical axis: the lateral offset is left (the nonholonomy the thesis notes).

#include "vsnav/control/robot_camera_jacobian.hpp"
#include "vsnav/control/servo_law.hpp"

namespace vsnav::control {

class PoseBasedServo final : public ServoLaw {
 public:
  PoseBasedServo(const ServoLawParams& params, const Eigen::Isometry3d& robot_T_cam);
  std::string_view name() const override { return "pbvs"; }
  ServoOutput compute(const ServoInput& input) const override;
  bool needs_image_points() const override { return false; }

 private:
  ServoLawParams params_;
  RobotCameraJacobian jacobian_;
};

}  // namespace vsnav::control
