#include "vsnav/control/servo_law.hpp"

#include <cmath>

#include "vsnav/control/control_parameters.hpp"
#include "vsnav/control/goal_reaching.hpp"
#include "vsnav/control/hybrid_servo.hpp"
#include "vsnav/control/image_based_servo.hpp"
#include "vsnav/control/pose_based_servo.hpp"
#include "vsnav/control/spherical_servo.hpp"
#include "vsnav/parameter_checks.hpp"

namespace vsnav::control {

void validate(const ServoLawParams& params, const std::string& key_path) {
  servo_law_parameters().validate(params, key_path);
}

const std::vector<std::string>& servo_law_names() {
  static const std::vector<std::string> names{"ijp",  "ijpu",          "ijc",   "ijcu",
                                              "pbvs", "2.5d",          "sibvs", "sibvs-scaled-error",
                                              "sibvs-scaled-velocity", "goal-reaching"};
  return names;
}

std::unique_ptr<ServoLaw> make_servo_law(std::string_view name, const ServoLawParams& params,
                                         const Eigen::Isometry3d& robot_T_cam) {
  if (name == "ijp") {
    return std::make_unique<ImageBasedServo>(ImageFeatureKind::points, params, robot_T_cam);
  }
  if (name == "ijpu") {
    return std::make_unique<ImageBasedServo>(ImageFeatureKind::points_uniform, params, robot_T_cam);
  }
  if (name == "ijc") {
    return std::make_unique<ImageBasedServo>(ImageFeatureKind::centroid, params, robot_T_cam);
  }
  if (name == "ijcu") {
    return std::make_unique<ImageBasedServo>(ImageFeatureKind::centroid_uniform, params, robot_T_cam);
  }
  if (name == "pbvs") {
    return std::make_unique<PoseBasedServo>(params, robot_T_cam);
  }
  if (name == "2.5d") {
    return std::make_unique<HybridServo>(params, robot_T_cam);
  }
  if (name == "sibvs") {
    return std::make_unique<SphericalServo>(SphericalServoMode::constant_velocity, params, robot_T_cam);
  }
  if (name == "sibvs-scaled-error") {
    return std::make_unique<SphericalServo>(SphericalServoMode::scaled_error, params, robot_T_cam);
  }
  if (name == "sibvs-scaled-velocity") {
    return std::make_unique<SphericalServo>(SphericalServoMode::scaled_velocity, params, robot_T_cam);
  }
  if (name == "goal-reaching") {
    return std::make_unique<GoalReachingServo>(params, robot_T_cam);
  }
  std::string known;
  for (const std::string& candidate : servo_law_names()) {
    known += (known.empty() ? "" : ", ") + candidate;
  }
  throw ConfigError("servo.law", "unknown servo law '" + std::string(name) + "' (allowed: " + known + ")");
}

double image_point_error(const ServoInput& input) {
  double squared = 0.0;
  for (const ServoPoint& p : input.points) {
    squared += (p.current - p.desired).squaredNorm();
  }
  return std::sqrt(squared);
}

ErrorGrowthStop::ErrorGrowthStop(int growth_ticks, double tolerance)
    : growth_ticks_(growth_ticks), tolerance_(tolerance) {
  if (growth_ticks < 1) {
    throw ConfigError("servo.growth_ticks", "must be >= 1 (got " + std::to_string(growth_ticks) + ")");
  }
  require_non_negative(tolerance, "servo", "error_tolerance");
}

bool ErrorGrowthStop::update(double error_norm) {
  require_finite_argument(error_norm, "servo error norm");
  if (error_norm < tolerance_) {
    return true;
  }
  if (previous_ >= 0.0 && error_norm < previous_) {
    has_decreased_ = true;
  }
  growing_for_ = has_decreased_ && error_norm > previous_ ? growing_for_ + 1 : 0;
  previous_ = error_norm;
  return growing_for_ >= growth_ticks_;
}

}  // namespace vsnav::control
