#pragma once

// The navigator's goal task on spherical features (THESIS §8): the poster's corners as
// bearings on the camera's unit sphere instead of normalized image points. A perspective point x = X/Z is
// undefined for a corner behind the image plane (Z ≤ 0) and unbounded near it, so a virtual target that a
// detour or a turn puts beside or behind the camera cannot be servoed on; a bearing P/‖P‖ is defined for every
// direction. While the target is tracked the corners' pixels are lifted onto the sphere through K⁻¹; while it
// is lost the bearings are those of TargetMemory's virtual corners (the remembered plane carried by odometry),
// in front of the camera or not.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vsnav/control/goal_reaching.hpp"
#include "vsnav/control/servo_law.hpp"
#include "vsnav/control/spherical_features.hpp"
#include "vsnav/control/spherical_servo.hpp"
#include "vsnav/control/spherical_switching.hpp"
#include "vsnav/geometry/pinhole_camera.hpp"
#include "vsnav/vision/poster_quad.hpp"

namespace vsnav::navigation {

/// The features the goal task's law sees (`navigator.servo.features`).
enum class FeatureModel {
  perspective,  //!< "perspective": normalized image points (x, y) = (X/Z, Y/Z); undefined for a corner with Z ≤ 0
  spherical,    //!< "spherical": bearings P/‖P‖ on the unit sphere, defined in every direction (THESIS §8)
};

/// "perspective" or "spherical"; throws ConfigError (`<key_path>`) naming both for anything else.
FeatureModel feature_model_from_name(std::string_view name, const std::string& key_path = "servo.features");
std::string_view to_string(FeatureModel model);

/// The law of THESIS §8's four-step switching scheme (control::SphericalSwitchingServo), which ends at the
/// desired pose; a navigation law name because the scheme's state (its step) is real and lives here.
inline constexpr std::string_view kSwitchingLawName = "sibvs-switching";

/// The laws that work on sphere points: "sibvs", "sibvs-scaled-error", "sibvs-scaled-velocity" (control's
/// spherical laws (a)–(c)) and "sibvs-switching" (the scheme). `servo.features = spherical` needs one of them.
const std::vector<std::string>& spherical_law_names();
bool is_spherical_law(std::string_view law);

/// Throws ConfigError for the spherical features with a law that is not spherical (`<key_path>.features`,
/// naming the spherical laws). The switching parameters' ranges are their table's (control_parameters.hpp).
void validate_spherical_servo(std::string_view law, FeatureModel features, const std::string& key_path);

/// The corners' pixels lifted onto the unit sphere: K⁻¹ (u, v, 1) normalized, in the optical frame (z forward,
/// x right, y down).
std::array<Eigen::Vector3d, 4> lift_to_sphere(const vision::Quad& pixels, const geometry::PinholeCamera& camera);

/// The bearings P/‖P‖ of points given in the optical frame [m]; throws InputError for a point at the centre.
std::array<Eigen::Vector3d, 4> bearings_of(const std::array<Eigen::Vector3d, 4>& cam_points);

/// What the spherical laws see of the target from a camera at `desired_T_current` (goal camera frame):
/// current bearings and distances ‖P‖ of `cam_corners` (or the `measured_bearings` of a tracked view with
/// those distances), desired ones of `desired_corners` (the corners in the goal camera frame). Throws
/// InputError for a corner at the camera centre.
control::SphericalServoInput spherical_target_view(
    const std::array<Eigen::Vector3d, 4>& cam_corners, const std::array<Eigen::Vector3d, 4>& desired_corners,
    const Eigen::Isometry3d& desired_T_current,
    const std::optional<std::array<Eigen::Vector3d, 4>>& measured_bearings = std::nullopt);

/// The goal task on sphere points: one of spherical_law_names(). State is real for the switching scheme (its
/// step); copy the task to simulate it ahead (motion prediction) without advancing the real one.
///
/// The scheme plans its steps 1–2 from the pose estimated when it starts; on a real robot that estimate is off
/// (d* not yet measured by odometry, a far poster's noisy homography), so step 2 can end off the goal axis,
/// which step 4 (a straight line) cannot correct: it comes to rest beside the goal. The task therefore plans
/// again, from step 1, when step 4 has brought the robot within `replan_distance` of the goal along the axis and
/// finds it more than `replan_offset` to the side; the estimate is better there (d* measured on the way, the
/// poster close), so the second plan ends within the offset. Far from the goal the estimate is too noisy to
/// re-plan on.
class SphericalGoalTask {
 public:
  /// `replan_offset`, `replan_distance` [m] > 0. Throws ConfigError (`servo.law`) for a law that is not spherical, and for
  /// invalid parameters.
  SphericalGoalTask(std::string_view law, const control::ServoLawParams& law_params,
                    const control::SphericalSwitchingParams& switching_params, const Eigen::Isometry3d& robot_T_cam,
                    double replan_offset = 0.015, double replan_distance = 0.1);

  /// The command for this view; advances the switching scheme's step. at_goal: the scheme is done (the laws
  /// (a)–(c) have no stop of their own). Throws InputError as the laws do for inputs that do not fit them.
  control::ServoOutput compute(const control::SphericalServoInput& view);

  /// The switching scheme starts again from its first step at the next compute (after an avoidance has
  /// moved the robot off the path the scheme planned); nothing for the other laws.
  void restart();

  /// The switching scheme's step (nothing for the other laws).
  std::optional<control::SwitchingStep> switching_step() const;

  /// Whether at_goal is a stop of the task's own at the desired pose (the switching scheme); the laws (a)–(c)
  /// are stopped by ErrorGrowthStop.
  bool has_own_stop() const { return switching_.has_value(); }

 private:
  control::SphericalSwitchingParams switching_params_;
  Eigen::Isometry3d robot_T_cam_;
  double replan_offset_;
  double replan_distance_;
  std::optional<control::SphericalServo> law_;
  std::optional<control::SphericalSwitchingServo> switching_;
};

}  // namespace vsnav::navigation
