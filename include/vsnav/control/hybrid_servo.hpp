#pragma once

// 2½-D (hybrid) visual servoing (THESIS §6, Malis): s = (x, y, log(Z/Z*), θu) of a reference point (the
// target's 3-D centroid, seen at its depth-weighted image centroid) and of the rotation, e decays as
// ė = −λ e in the least-squares sense of what the unicycle can do: (υ, ω) = −λ (L J)⁺ e.

#include "vsnav/control/robot_camera_jacobian.hpp"
#include "vsnav/control/servo_law.hpp"

namespace vsnav::control {

class HybridServo final : public ServoLaw {
 public:
  HybridServo(const ServoLawParams& params, const Eigen::Isometry3d& robot_T_cam);
  std::string_view name() const override { return "2.5d"; }
  ServoOutput compute(const ServoInput& input) const override;

 private:
  ServoLawParams params_;
  RobotCameraJacobian jacobian_;
};

}  // namespace vsnav::control
