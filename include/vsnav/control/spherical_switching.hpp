#pragma once

// The four-step switching scheme of THESIS §8 (§3.6.4.5, after López-Nicolás / Mariottini): a single law
// driven by a constant υ cannot end at the desired pose of a unicycle (nonholonomy), a sequence of simple
// motions can. On symmetric virtual features (symmetric_features.hpp) in the modified sphere frame:
//   1. turn on the spot to face the goal axis (the x axis of the desired robot frame): heading ∓π/2 by the
//      sign of the lateral offset (eqs. 3.45–3.46); skipped with step 2 when the robot is already within the
//      cone σ behind the goal;
//   2. drive straight onto that axis: the azimuth φ_g of the virtual points' centroid, which lies on the axis,
//      is brought to its value for "robot centre on the axis", ±π/2 for a camera over the wheel axle
//      (eqs. 3.47–3.49);
//   3. turn on the spot to the reference heading (θ* = 0);
//   4. drive along the axis to the goal: ω by §6's formula with the spherical matrix (eq. 3.12),
//      υ = −λ L_υ⁺ e (eq. 3.48) so that the robot slows down onto the goal instead of passing it.
// The headings of steps 1 and 3 are uθ_z of the rotation between the current and desired frames and the
// lateral offset the direction of t (both from the homography's decomposition, THESIS §2), which the input's
// desired_T_current carries.

#include <Eigen/Geometry>
#include <string>
#include <string_view>

#include "vsnav/control/spherical_features.hpp"
#include "vsnav/control/unicycle.hpp"

namespace vsnav::control {

enum class SwitchingStep {
  face_axis,      //!< 1: pure rotation to face the goal axis
  reach_axis,     //!< 2: straight line onto the goal axis
  align_heading,  //!< 3: pure rotation to the reference heading
  approach_goal,  //!< 4: straight line along the axis to the goal
  done,           //!< at the goal: the command is zero
};

/// "face-axis", "reach-axis", "align-heading", "approach-goal", "done".
std::string_view switching_step_name(SwitchingStep step);

/// 1-based step number of THESIS §8 (done = 5).
int switching_step_number(SwitchingStep step);

struct SphericalSwitchingParams {
  double rotation_gain = 0.5;          //!< λ [1/s] of the pure rotations (eq. 3.46) and of ω in step 4, > 0
  double translation_gain = 0.5;       //!< λ [1/s] of the straight lines (eq. 3.48), > 0
  double skip_cone = 0.0017;           //!< σ [rad] (0.1°): steps 1–2 are skipped within this cone behind the goal, [0, π/2)
  double heading_tolerance = 1e-4;     //!< [rad] steps 1 and 3 end below this heading error, > 0
  double axis_tolerance = 1e-3;        //!< [m] step 2 ends with the robot centre this close to the axis, > 0
  double goal_tolerance = 1e-3;        //!< [rad] step 4 ends when ‖e‖ of the virtual features is below this, > 0
  double max_linear_velocity = 0.3;    //!< [m/s] bound on |υ| (THESIS §9's υ), > 0
  double max_angular_velocity = 0.5;   //!< [rad/s] bound on |ω|, > 0
};

/// Throws ConfigError naming the first field out of its range; `key_path` prefixes the names.
void validate(const SphericalSwitchingParams& params, const std::string& key_path = "switching");

struct SwitchingOutput {
  geometry::UnicycleVelocity command;                    //!< zero once done
  SwitchingStep step = SwitchingStep::face_axis;  //!< the step that produced the command
  double step_error = 0.0;  //!< that step's error: heading [rad] (1, 3), distance to the axis [m] (2), ‖e‖ [rad] (4)
  bool at_goal = false;     //!< step 4 has ended
};

/// The scheme's state is real: the current step and the heading step 1 aims at.
class SphericalSwitchingServo {
 public:
  /// `robot_T_cam`: a level forward camera (the modified sphere frame then has the robot's axes). Throws
  /// ConfigError for invalid parameters or a camera that is not level and forward-looking.
  SphericalSwitchingServo(const SphericalSwitchingParams& params, const Eigen::Isometry3d& robot_T_cam);

  /// One tick on the target's points (made symmetric here); advances the step when its end condition
  /// holds. Throws InputError as symmetric_virtual_input does.
  SwitchingOutput compute(const SphericalServoInput& input);

  SwitchingStep step() const { return step_; }

 private:
  SphericalSwitchingParams params_;
  Eigen::Isometry3d robot_T_sphere_;
  bool started_ = false;
  SwitchingStep step_ = SwitchingStep::face_axis;
  double step1_heading_ = 0.0;  // [rad] ∓π/2, chosen when the scheme starts
};

}  // namespace vsnav::control
