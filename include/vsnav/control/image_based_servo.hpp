#pragma once

// Image-based servoing of the unicycle (THESIS §6): υ is given (constant or a profile) and
// ω = −L_{s,ω}⁺ (λ e + L_{s,υ} υ), e = s − s*, with L_{s,υ} = L_s J_υ and L_{s,ω} = L_s J_ω.

#include "vsnav/control/robot_camera_jacobian.hpp"
#include "vsnav/control/servo_law.hpp"

namespace vsnav::control {

/// Which features and depths (the variants of THESIS §6).
enum class ImageFeatureKind {
  points,              //!< IJP: every point, each at its estimated depth
  points_uniform,      //!< IJPU: every point, all at the uniform depth
  centroid,            //!< IJC: the centroid of the points, the mean of their interaction matrices
  centroid_uniform,    //!< IJCU: the centroid, the points at the uniform depth
};

class ImageBasedServo final : public ServoLaw {
 public:
  /// Throws ConfigError for invalid parameters.
  ImageBasedServo(ImageFeatureKind kind, const ServoLawParams& params, const Eigen::Isometry3d& robot_T_cam);
  std::string_view name() const override;
  ServoOutput compute(const ServoInput& input) const override;
  bool stops_on_point_error() const override { return true; }

 private:
  ImageFeatureKind kind_;
  ServoLawParams params_;
  RobotCameraJacobian jacobian_;
};

}  // namespace vsnav::control
