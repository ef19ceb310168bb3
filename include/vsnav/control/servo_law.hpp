#pragma once

// Visual servoing of the unicycle (THESIS §6): the laws are interchangeable strategies, chosen by name
// (make_servo_law), that turn what the camera sees into a robot command.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vsnav/control/unicycle.hpp"

namespace vsnav::control {

/// One target point as the laws see it.
struct ServoPoint {
  Eigen::Vector2d current = Eigen::Vector2d::Zero();  //!< s: normalized image coordinates in the current view
  Eigen::Vector2d desired = Eigen::Vector2d::Zero();  //!< s*: the same point in the reference image
  std::optional<double> current_depth;  //!< [m] estimated depth Z in the current view (IJP, IJC, 2½-D, spherical)
  std::optional<double> desired_depth;  //!< [m] depth Z* in the reference view (2½-D; spherical: the target plane)
};

/// What a law is given at one tick: image features as values, and the metric relative pose where a law
/// needs it (decomposed from the homography and scaled by the plane distance, whoever computed it).
struct ServoInput {
  std::vector<ServoPoint> points;
  /// Pose of the current camera frame in the desired (reference) camera frame [m] (PBVS, 2½-D, goal-reaching).
  Eigen::Isometry3d desired_T_current = Eigen::Isometry3d::Identity();
};

/// How the image-based laws choose υ (THESIS §6: "υ constant or a profile").
enum class LinearVelocityMode {
  constant,  //!< υ = linear_velocity
  profile,   //!< υ = linear_velocity · tanh(‖s − s*‖ / profile_error_scale), ‖s − s*‖ over every point (also for
             //!< the centroid laws, whose own error carries no distance): full speed far away, slowing near the goal
};

/// Gains of the goal-reaching law (a smooth law on the pose, Aicardi et al. 1995), with its stop criterion.
struct GoalReachingGains {
  double distance_gain = 0.3;       //!< γ [1/s] υ = γ e cos α, > 0
  double bearing_gain = 1.0;        //!< k [1/s] weight of α in ω, > 0
  double heading_weight = 2.0;      //!< h [1] weight of the final-heading term θ in ω, > 0
  double position_tolerance = 0.01;   //!< [m] the goal is reached when the position error is below this, > 0 ...
  double heading_tolerance = 0.005;   //!< [rad] ... and the heading error below this (≈ 0.3°), > 0
};

/// Gains of the spherical laws (b) and (c) of THESIS §8 (spherical_servo.hpp), the thesis's values.
struct SphericalServoGains {
  double lambda_theta = 0.01;   //!< λ_θ [1/s] of the scaled-error law, > 0
  double lambda_phi = 0.1;      //!< λ_φ [1/s] of the scaled-error law, > 0
  double lambda_linear = 0.03;  //!< λ_υ [1/s] of the scaled-velocity law, > 0
  double lambda_angular = 0.1;  //!< λ_ω [1/s] of the scaled-velocity law, > 0
};

/// Parameters shared by the laws (defaults: THESIS §9's υ = 0.3 m/s and λ = 0.1 of its servo simulations).
struct ServoLawParams {
  double gain = 0.1;                 //!< λ [1/s] of e decaying as ė = −λ e, > 0
  LinearVelocityMode linear_velocity_mode = LinearVelocityMode::constant;  //!< image-based laws only
  double linear_velocity = 0.3;      //!< [m/s] υ (constant) or its maximum (profile), > 0
  double profile_error_scale = 0.05; //!< [1] ‖e‖ (normalized image units) at which the profile gives tanh(1)·υ, > 0
  double uniform_depth = 2.0;        //!< [m] the depth every point is assumed at by IJPU and IJCU, > 0
  double max_linear_velocity = 0.3;  //!< [m/s] bound on |υ| for the pose-based laws, > 0
  double max_angular_velocity = 1.0; //!< [rad/s] bound on |ω| for the pose-based laws, > 0
  GoalReachingGains goal;            //!< the goal-reaching law
  SphericalServoGains spherical;     //!< the spherical laws
};

/// Throws ConfigError naming the first field out of its range; `key_path` prefixes the names.
void validate(const ServoLawParams& params, const std::string& key_path = "servo");

struct ServoOutput {
  geometry::UnicycleVelocity command;   //!< the robot command (zero once at_goal)
  double error_norm = 0.0;   //!< ‖e‖ of the law's own feature error
  bool at_goal = false;      //!< the law's own stop criterion holds (only the goal-reaching law has one that
                             //!< ends at the desired pose; the others are stopped by ErrorGrowthStop)
};

/// One visual servo law. Implementations are stateless; `compute` throws InputError for inputs that do not
/// fit the law (too few points, a depth it needs missing or not positive).
class ServoLaw {
 public:
  virtual ~ServoLaw() = default;
  virtual std::string_view name() const = 0;
  virtual ServoOutput compute(const ServoInput& input) const = 0;

  /// Whether `compute` reads the target's points in the image; a law that needs only `desired_T_current` can
  /// servo on a virtual target behind the camera.
  virtual bool needs_image_points() const { return true; }
  /// Whether `at_goal` is a stop of the law's own at the desired pose; the other laws are stopped by
  /// ErrorGrowthStop.
  virtual bool has_own_stop() const { return false; }
  /// Whether the error-growth stop of THESIS §6 watches image_point_error (every point) rather than the law's
  /// own ‖e‖.
  virtual bool stops_on_point_error() const { return false; }
};

/// The laws by name: "ijp", "ijpu", "ijc", "ijcu" (image-based, image_based_servo.hpp), "pbvs"
/// (pose_based_servo.hpp), "2.5d" (hybrid_servo.hpp), "sibvs", "sibvs-scaled-error", "sibvs-scaled-velocity"
/// (spherical_servo.hpp), "goal-reaching" (goal_reaching.hpp). `robot_T_cam`:
/// the camera's mounting on the robot (robot_camera_jacobian). Throws ConfigError for an unknown name (the
/// message lists the known ones) or invalid parameters.
std::unique_ptr<ServoLaw> make_servo_law(std::string_view name, const ServoLawParams& params,
                                         const Eigen::Isometry3d& robot_T_cam);

/// Every name make_servo_law accepts, in the order of THESIS §6.
const std::vector<std::string>& servo_law_names();

/// ‖s − s*‖ over every point of the input (normalized image units): the visual error that tells how far the
/// view is from the reference, whichever features a law uses.
double image_point_error(const ServoInput& input);

/// The thesis's stop for laws that cannot end at the desired pose with a constant υ: stop once the error
/// (image_point_error for the image-based laws) has grown for `growth_ticks` ticks in a row after having
/// decreased (the robot has passed its closest approach; an error that grows from the start, while the robot
/// turns, does not stop it), or when it is below `tolerance`. State is real: the previous error, whether it
/// has decreased yet and the run of growth.
class ErrorGrowthStop {
 public:
  /// Throws ConfigError for growth_ticks < 1 or tolerance < 0.
  explicit ErrorGrowthStop(int growth_ticks = 3, double tolerance = 1e-4);
  /// Feeds this tick's ‖e‖; true when the robot should stop.
  bool update(double error_norm);

 private:
  int growth_ticks_;
  double tolerance_;
  double previous_ = -1.0;
  bool has_decreased_ = false;
  int growing_for_ = 0;
};

}  // namespace vsnav::control
