#pragma once

// Spherical image-based visual servoing of the unicycle (THESIS §8, Appendix C): the points are taken on the
// unit sphere, in the thesis's modified frame (x = optical axis, y left, z up), so a target ahead sits at the
// equator (θ ≈ π/2, φ ≈ 0), far from the poles where the azimuth is undefined. Features (θ, φ) per point,
// interaction matrix control::spherical_interaction_matrix, robot Jacobian in that frame (eq. 3.38).

#include "vsnav/control/robot_camera_jacobian.hpp"
#include "vsnav/control/servo_law.hpp"
#include "vsnav/control/spherical_features.hpp"

namespace vsnav::control {

/// The three control laws of THESIS §8.
enum class SphericalServoMode {
  constant_velocity,  //!< (a) "sibvs": υ given, ω = −L_ω⁺(λ e + L_υ υ)
  scaled_error,       //!< (b) "sibvs-scaled-error": (υ, ω) = −(L J)⁺ Λ e, Λ = diag(λ_θ, λ_φ) per point
  scaled_velocity,    //!< (c) "sibvs-scaled-velocity": (υ, ω) = −diag(λ_υ, λ_ω) (L J)⁺ e
};

class SphericalServo final : public ServoLaw {
 public:
  /// Throws ConfigError for invalid parameters.
  SphericalServo(SphericalServoMode mode, const ServoLawParams& params, const Eigen::Isometry3d& robot_T_cam);
  std::string_view name() const override;
  /// Needs the current and desired depths (the points' distances R follow from them): compute_spherical of
  /// spherical_input(input).
  ServoOutput compute(const ServoInput& input) const override;
  /// The law on sphere points directly (points behind the camera or in its image plane included). Throws
  /// InputError as spherical_feature_error does, and for the scaled laws when L J is singular.
  ServoOutput compute_spherical(const SphericalServoInput& input) const;

 private:
  SphericalServoMode mode_;
  ServoLawParams params_;
  RobotCameraJacobian jacobian_;  // in the modified sphere frame
};

}  // namespace vsnav::control
