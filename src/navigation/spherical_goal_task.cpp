#include "vsnav/navigation/spherical_goal_task.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "vsnav/error.hpp"
#include "vsnav/parameter_checks.hpp"

namespace vsnav::navigation {

namespace {

std::optional<control::SphericalServoMode> spherical_mode(std::string_view law) {
  if (law == "sibvs") {
    return control::SphericalServoMode::constant_velocity;
  }
  if (law == "sibvs-scaled-error") {
    return control::SphericalServoMode::scaled_error;
  }
  if (law == "sibvs-scaled-velocity") {
    return control::SphericalServoMode::scaled_velocity;
  }
  return std::nullopt;
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) {
    text += (text.empty() ? "" : ", ") + name;
  }
  return text;
}

}  // namespace

FeatureModel feature_model_from_name(std::string_view name, const std::string& key_path) {
  if (name == "perspective") {
    return FeatureModel::perspective;
  }
  if (name == "spherical") {
    return FeatureModel::spherical;
  }
  throw ConfigError(key_path, "must be perspective or spherical (got '" + std::string(name) + "')");
}

std::string_view to_string(FeatureModel model) {
  return model == FeatureModel::perspective ? "perspective" : "spherical";
}

const std::vector<std::string>& spherical_law_names() {
  static const std::vector<std::string> names{"sibvs", "sibvs-scaled-error", "sibvs-scaled-velocity",
                                              std::string(kSwitchingLawName)};
  return names;
}

bool is_spherical_law(std::string_view law) {
  const std::vector<std::string>& names = spherical_law_names();
  return std::find(names.begin(), names.end(), law) != names.end();
}

void validate_spherical_servo(std::string_view law, FeatureModel features, const std::string& key_path) {
  if (features == FeatureModel::spherical && !is_spherical_law(law)) {
    throw ConfigError(key_path + ".features", "spherical needs a law on sphere points (servo.law one of " +
                                                  joined(spherical_law_names()) + "; got '" + std::string(law) + "')");
  }
}

std::array<Eigen::Vector3d, 4> lift_to_sphere(const vision::Quad& pixels, const geometry::PinholeCamera& camera) {
  std::array<Eigen::Vector3d, 4> bearings;
  for (std::size_t i = 0; i < 4; ++i) {
    bearings[i] = camera.unproject(pixels[i]).normalized();
  }
  return bearings;
}

std::array<Eigen::Vector3d, 4> bearings_of(const std::array<Eigen::Vector3d, 4>& cam_points) {
  std::array<Eigen::Vector3d, 4> bearings;
  for (std::size_t i = 0; i < 4; ++i) {
    const double norm = cam_points[i].norm();
    if (!(norm > 1e-9) || !std::isfinite(norm)) {
      throw InputError("spherical features: corner " + std::to_string(i) +
                       " is at the camera centre (or not finite): it has no bearing");
    }
    bearings[i] = cam_points[i] / norm;
  }
  return bearings;
}

control::SphericalServoInput spherical_target_view(const std::array<Eigen::Vector3d, 4>& cam_corners,
                                                   const std::array<Eigen::Vector3d, 4>& desired_corners,
                                                   const Eigen::Isometry3d& desired_T_current,
                                                   const std::optional<std::array<Eigen::Vector3d, 4>>& measured_bearings) {
  const std::array<Eigen::Vector3d, 4> current = measured_bearings ? *measured_bearings : bearings_of(cam_corners);
  const std::array<Eigen::Vector3d, 4> desired = bearings_of(desired_corners);
  control::SphericalServoInput view;
  for (std::size_t i = 0; i < 4; ++i) {
    view.current_bearings.push_back(current[i]);
    view.current_distances.push_back(cam_corners[i].norm());
    view.desired_bearings.push_back(desired[i]);
    view.desired_distances.push_back(desired_corners[i].norm());
  }
  view.desired_T_current = desired_T_current;
  return view;
}

SphericalGoalTask::SphericalGoalTask(std::string_view law, const control::ServoLawParams& law_params,
                                     const control::SphericalSwitchingParams& switching_params,
                                     const Eigen::Isometry3d& robot_T_cam, double replan_offset,
                                     double replan_distance)
    : switching_params_(switching_params),
      robot_T_cam_(robot_T_cam),
      replan_offset_(replan_offset),
      replan_distance_(replan_distance) {
  require_positive(replan_offset_, "servo", "switching_replan_offset", "m");
  require_positive(replan_distance_, "servo", "switching_replan_distance", "m");
  if (law == kSwitchingLawName) {
    switching_.emplace(switching_params_, robot_T_cam_);
  } else if (const std::optional<control::SphericalServoMode> mode = spherical_mode(law)) {
    law_.emplace(*mode, law_params, robot_T_cam_);
  } else {
    throw ConfigError("servo.law", "'" + std::string(law) + "' is not a law on sphere points (spherical laws: " +
                                       joined(spherical_law_names()) + ")");
  }
}

control::ServoOutput SphericalGoalTask::compute(const control::SphericalServoInput& view) {
  if (law_) {
    return law_->compute_spherical(view);
  }
  control::SwitchingOutput output = switching_->compute(view);
  const geometry::Pose2 goal_T_robot = control::goal_T_robot_from_camera(view.desired_T_current, robot_T_cam_);
  if (output.step == control::SwitchingStep::approach_goal && std::abs(goal_T_robot.x) < replan_distance_ &&
      std::abs(goal_T_robot.y) > replan_offset_) {
    restart();
    output = switching_->compute(view);
  }
  return {output.command, output.step_error, output.at_goal};
}

void SphericalGoalTask::restart() {
  if (switching_) {
    switching_.emplace(switching_params_, robot_T_cam_);
  }
}

std::optional<control::SwitchingStep> SphericalGoalTask::switching_step() const {
  if (switching_) {
    return switching_->step();
  }
  return std::nullopt;
}

}  // namespace vsnav::navigation
