#pragma once

// Motion estimation (THESIS §7, Perception & estimation): the robot's pose in a fixed odometry frame at every
// tick, from whichever sensor measures motion. The estimators are strategies chosen by name
// (`navigator.motion`): wheel odometry here; stereo visual odometry (Appendix B.6) plugs in behind the same
// interface.

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/navigation/sensor_frame.hpp"

namespace vsnav::navigation {

/// Which sensor measures the robot's motion.
enum class MotionSource {
  wheel_odometry,  //!< "odometry": the base's integrated odometry, extrapolated between readings
};

/// "odometry"; throws ConfigError (`<key_path>`) listing the names for anything else.
MotionSource motion_source_from_name(std::string_view name, const std::string& key_path = "motion");
std::string_view to_string(MotionSource source);

/// The robot's motion at one tick.
struct MotionEstimate {
  double stamp = 0.0;            //!< [s] the tick
  geometry::Pose2 odom_T_robot;  //!< [m, m, rad] pose in the odometry frame at `stamp`
  double linear = 0.0;           //!< υ [m/s] latest measured forward speed
  double angular = 0.0;          //!< ω [rad/s] latest measured turn rate
  bool valid = false;            //!< false until the first measurement arrived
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

/// The estimator for `source`.
std::unique_ptr<MotionEstimator> make_motion_estimator(MotionSource source);

}  // namespace vsnav::navigation
