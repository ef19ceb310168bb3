#pragma once

// The spherical IBVS simulations of THESIS §3.6 and Appendix C:
// - a free-flying camera (6 degrees of freedom) servoed on four points, with the features on the sphere in the
//   conventional or the modified frame, only the planar columns of eq. 3.37, or perspective image points;
// - the unicycle carrying a level camera, servoed by the three spherical laws or the four-step switching
//   scheme on symmetric virtual features.
// Perception is exact: the points' bearings and distances come from the geometry, and the pose the virtual
// features and the switching scheme need (THESIS: from the homography's decomposition) is the true one; the
// homography route is exercised with noise by the servo-laws experiment (servo_simulation.hpp).

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "vsnav/control/robot_camera_jacobian.hpp"
#include "vsnav/control/servo_law.hpp"
#include "vsnav/control/spherical_switching.hpp"
#include "vsnav/control/unicycle.hpp"
#include "vsnav/geometry/pose2.hpp"
#include "vsnav/geometry/se3.hpp"
#include "vsnav/geometry/spherical_camera.hpp"

namespace vsnav::experiments {

/// How the free camera computes its twist, v = −λ L⁺ e.
enum class CameraServoModel {
  sphere_conventional,     //!< (θ, φ) in the optical frame (z = optical axis), 6 DOF
  sphere_modified,         //!< (θ, φ) in the modified frame (x = optical axis, y left, z up), 6 DOF
  sphere_modified_planar,  //!< the modified frame, only (υ_x, υ_y, ω_z) (eq. 3.37)
  perspective,             //!< normalized image points, L_p at the true depths (THESIS §6)
};

/// "sphere-conventional", "sphere-modified", "sphere-modified-planar", "perspective".
std::string camera_servo_model_name(CameraServoModel model);

/// The thesis's camera poses: position [m] and roll-pitch-yaw [rad] with R = R_x(roll) R_y(pitch) R_z(yaw), the
/// pose of the optical frame in the world. With it (0, 2.5, 0), (π/2, 0, π) looks at the origin along −y with
/// the image's y axis down (−z), as Appendix C's desired view of its four points.
Eigen::Isometry3d thesis_camera_pose(const Eigen::Vector3d& position, double roll, double pitch, double yaw);

struct CameraServoCase {
  std::vector<Eigen::Vector3d> world_points;  //!< [m]
  Eigen::Isometry3d world_T_desired = Eigen::Isometry3d::Identity();  //!< optical frame at the goal
  Eigen::Isometry3d world_T_start = Eigen::Isometry3d::Identity();    //!< optical frame at the start
  CameraServoModel model = CameraServoModel::sphere_conventional;
  bool symmetric_virtual = false;  //!< servo on control::symmetric_virtual_input of the points (sphere models)
};

struct CameraServoSettings {
  double gain = 0.1;          //!< λ [1/s] (THESIS §9)
  double sample_time = 0.1;   //!< [s]
  double duration = 120.0;    //!< [s] the run is cut there
  double stop_error = 1e-7;   //!< [rad or normalized units] ‖e‖ at which the run ends early, ≥ 0
  double max_distance = 100.0;  //!< [m] a camera this far from the goal has diverged (perspective retreat)
};

struct CameraServoSample {
  double t = 0.0;                                            //!< [s]
  Eigen::Isometry3d world_T_cam = Eigen::Isometry3d::Identity();  //!< optical frame
  control::Twist twist = control::Twist::Zero();  //!< applied over the next period, in the model's frame (the sphere
                                                  //!< frame; optical for perspective)
  Eigen::VectorXd error;                          //!< e = s − s*
  std::vector<geometry::SphericalPoint> view;     //!< (θ, φ) of the servoed points in the model's sphere frame
                                                  //!< (the conventional one for perspective)
};

struct CameraServoRun {
  std::vector<CameraServoSample> samples;
  std::vector<geometry::SphericalPoint> desired_view;  //!< (θ*, φ*) of the servoed points, frame as in the samples
  std::string stop_reason;  //!< "converged", "time out", "diverged", "target behind the image plane"
  double final_position_error_m = 0.0;
  double final_rotation_error_deg = 0.0;
};

/// Throws InputError for fewer than 4 points or settings out of range.
CameraServoRun simulate_camera_servo(const CameraServoCase& servo_case, const CameraServoSettings& settings = {});

/// The robot world: the goal is the robot at the origin heading +x; the target points are fixed in that frame.
struct SphericalRobotScenario {
  Eigen::Isometry3d robot_T_cam = geometry::robot_T_cam(0.2, 0.0, 1.0);  //!< level, 0.2 m ahead, 1 m high
  /// Appendix C's 2 m square hung vertically 2.5 m in front of the goal camera, centred at its height.
  std::vector<Eigen::Vector3d> target_points{{2.7, 1.0, 2.0}, {2.7, -1.0, 2.0}, {2.7, -1.0, 0.0}, {2.7, 1.0, 0.0}};
  double sample_time = 0.1;    //!< [s]
  double max_duration = 300.0; //!< [s]
  int growth_ticks = 5;        //!< ErrorGrowthStop of the single laws
  control::ServoLawParams law_params;
  control::SphericalSwitchingParams switching;
  control::VelocityLimits limits;
};

struct SphericalRobotSample {
  double t = 0.0;                    //!< [s]
  geometry::Pose2 pose;              //!< goal_T_robot
  geometry::UnicycleVelocity command;  //!< applied (after the velocity limits)
  int step = 0;                      //!< switching step 1–4 (5: done); 0 for the single laws
  Eigen::VectorXd error;             //!< e of the virtual symmetric features (modified frame)
  std::vector<geometry::SphericalPoint> view;  //!< (θ, φ) of the virtual features (modified frame)
};

struct SphericalRobotRun {
  std::vector<SphericalRobotSample> samples;
  std::string stop_reason;  //!< "goal reached", "error grew", "time out"
  double final_position_error_m = 0.0;
  double final_heading_error_deg = 0.0;
  double duration_s = 0.0;
};

/// The robot methods: "sibvs", "sibvs-scaled-error", "sibvs-scaled-velocity" (THESIS §8 (a)–(c)) and "switching".
const std::vector<std::string>& spherical_robot_methods();

/// Runs `method` from `start` (goal_T_robot). Throws ConfigError for an unknown method or invalid parameters.
SphericalRobotRun simulate_spherical_robot(const std::string& method, const geometry::Pose2& start,
                                           const SphericalRobotScenario& scenario = {});

}  // namespace vsnav::experiments
