#pragma once

// Motion estimation (THESIS §7, Perception & estimation): the robot's pose in a fixed odometry frame at every
// tick, from whichever sensor measures motion. The estimators are strategies chosen by name
// (`navigator.motion`): wheel odometry, or stereo visual odometry (Appendix B.6) with wheel odometry filling
// in for the pairs it cannot measure.

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/navigation/mission_target.hpp"
#include "vsnav/navigation/sensor_frame.hpp"
#include "vsnav/vision/stereo_odometry.hpp"

namespace vsnav::navigation {

/// Which sensor measures the robot's motion.
enum class MotionSource {
  wheel_odometry,  //!< "odometry": the base's integrated odometry, extrapolated between readings
  stereo,          //!< "stereo": stereo visual odometry on the camera pair, wheel odometry where it fails
};

/// "odometry" or "stereo"; throws ConfigError (`<key_path>`) listing the names for anything else.
MotionSource motion_source_from_name(std::string_view name, const std::string& key_path = "motion");
std::string_view to_string(MotionSource source);

/// The robot's motion at one tick.
struct MotionEstimate {
  double stamp = 0.0;            //!< [s] the tick
  geometry::Pose2 odom_T_robot;  //!< [m, m, rad] pose in the odometry frame at `stamp`
  double linear = 0.0;           //!< υ [m/s] latest measured forward speed
  double angular = 0.0;          //!< ω [rad/s] latest measured turn rate
  bool valid = false;            //!< false until the first measurement arrived
  /// The selected source could not measure this tick's data (stereo: the pair gave no motion, or one the
  /// plausibility checks refused) and wheel odometry gave the motion since the previous pair instead.
  bool fallback = false;
};

class MotionEstimator {
 public:
  virtual ~MotionEstimator() = default;
  virtual std::string_view name() const = 0;
  /// The estimate at `frame.stamp` from this frame's data and what came before.
  virtual MotionEstimate update(const SensorFrame& frame) = 0;
};

/// Wheel odometry: the latest reading's pose, moved to the tick's time by integrating its measured velocity
/// over the gap (exact unicycle motion), so that a tick between two readings still gets its own pose.
/// Readings older than the previous one are ignored.
class WheelOdometry final : public MotionEstimator {
 public:
  std::string_view name() const override { return "odometry"; }
  MotionEstimate update(const SensorFrame& frame) override;

 private:
  std::optional<OdometryReading> last_;
};

/// The stereo motion estimator's parameters (`navigator.stereo.*`): the visual odometry's own (its keys
/// directly under `stereo.`, e.g. `stereo.ransac.min_inliers`) and the plausibility checks of each measured
/// step. A ground robot moves in the floor's plane: a step that leaves it, or that disagrees grossly with
/// the wheels (by far more than any slip), is a wrong estimate, and wheel odometry replaces it.
struct StereoMotionParams {
  vision::StereoOdometryParams odometry;  //!< features, matching, refinement, RANSAC, keyframes, seed
  double max_vertical_step = 0.02;   //!< [m] largest vertical translation of the robot between two pairs, > 0
  double max_tilt_step = 0.035;      //!< [rad] largest roll/pitch of the robot between two pairs (2°), > 0
  /// [m] largest distance between the stereo and the wheel step's translations (15 Hz at 0.4 m/s moves
  /// 2.7 cm; 50 % slip is 1.3 cm), > 0
  double max_wheel_disagreement = 0.05;
  double max_wheel_disagreement_angle = 0.1;  //!< [rad] the same for the heading change (6°), > 0
};

/// Throws ConfigError naming `<prefix>.<field>` and its range; the visual odometry's own fields as
/// `<prefix>.<field>` too (`navigator.stereo.ransac.min_inliers`).
void validate(const StereoMotionParams& params, const std::string& prefix);

/// The planar part of a robot motion in 3-D (x forward, y left, z up), and how far it leaves the plane.
struct PlanarMotion {
  geometry::Pose2 a_T_b;  //!< [m, m, rad] translation in the floor plane and the yaw
  double vertical = 0.0;  //!< [m] |t_z|
  double tilt = 0.0;      //!< [rad] angle between the two frames' z axes (roll and pitch together)
};

/// `a_T_b`'s projection on the floor: (t_x, t_y, atan2(R₁₀, R₀₀)).
PlanarMotion planar_motion(const Eigen::Isometry3d& a_T_b);

/// Stereo visual odometry as the robot's motion source: at every tick with a stereo pair (`frame.image`
/// left, `frame.stereo` right) the camera's motion since the previous pair, moved to the robot's frame
/// (robot_T_cam · prev_T_cur · cam_T_robot) and projected on the floor; between pairs, and when the pair
/// gives no motion or an implausible one (fallback), the wheels' motion since the previous pair. The
/// odometry frame is the wheel odometry's at the first pair (the wheels' own frame before it).
class StereoMotionEstimator final : public MotionEstimator {
 public:
  /// Throws ConfigError for invalid params, InputError for an invalid rig.
  StereoMotionEstimator(const vision::StereoRig& rig, const Eigen::Isometry3d& robot_T_cam,
                        const StereoMotionParams& params = {});

  std::string_view name() const override { return "stereo"; }
  /// Throws InputError for a pair whose images are not 8-bit grey of the rig's size.
  MotionEstimate update(const SensorFrame& frame) override;

  /// Pairs the visual odometry could not measure (its failures and refused steps), the first pair excepted.
  int fallbacks() const { return fallbacks_; }
  const vision::StereoOdometry& odometry() const { return odometry_; }

 private:
  vision::StereoOdometry odometry_;
  Eigen::Isometry3d robot_T_cam_;
  Eigen::Isometry3d cam_T_robot_;
  StereoMotionParams params_;
  WheelOdometry wheels_;
  // At the previous pair: the estimated pose, the wheels' pose and its stamp.
  std::optional<geometry::Pose2> odom_T_pair_;
  geometry::Pose2 wheels_T_pair_;
  bool wheels_valid_at_pair_ = false;
  double pair_stamp_ = 0.0;
  int fallbacks_ = 0;
};

/// The estimator for `source`: stereo needs the target's stereo rig (ConfigError on `navigator.motion`
/// when it has none) and takes the camera mount from it.
std::unique_ptr<MotionEstimator> make_motion_estimator(MotionSource source, const StereoMotionParams& stereo = {},
                                                       const MissionTarget& target = {});

}  // namespace vsnav::navigation
