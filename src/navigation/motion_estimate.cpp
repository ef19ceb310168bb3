#include "vsnav/navigation/motion_estimate.hpp"

#include <cmath>

#include "vsnav/error.hpp"

namespace vsnav::navigation {

MotionSource motion_source_from_name(std::string_view name, const std::string& key_path) {
  if (name == "odometry") {
    return MotionSource::wheel_odometry;
  }
  if (name == "stereo") {
    throw ConfigError(key_path, "stereo visual odometry is not available in this build yet; use odometry");
  }
  throw ConfigError(key_path, "must be odometry (got '" + std::string(name) + "')");
}

std::string_view to_string(MotionSource source) {
  switch (source) {
    case MotionSource::wheel_odometry:
      return "odometry";
  }
  return "unknown";
}

MotionEstimate WheelOdometry::update(const SensorFrame& frame) {
  if (frame.odom) {
    const OdometryReading& reading = *frame.odom;
    const bool finite = std::isfinite(reading.stamp) && std::isfinite(reading.odom_T_robot.x) &&
                        std::isfinite(reading.odom_T_robot.y) && std::isfinite(reading.odom_T_robot.theta) &&
                        std::isfinite(reading.linear) && std::isfinite(reading.angular);
    if (!finite) {
      throw InputError("odometry reading at " + std::to_string(frame.stamp) + " s has a non-finite value");
    }
    if (!last_ || reading.stamp >= last_->stamp) {
      last_ = reading;
    }
  }
  MotionEstimate estimate;
  estimate.stamp = frame.stamp;
  if (!last_) {
    return estimate;
  }
  // Between readings the base keeps the velocity it measured last: move the pose to the tick's time.
  const double gap = frame.stamp - last_->stamp;
  estimate.odom_T_robot = gap > 0.0 ? geometry::unicycle_motion(last_->odom_T_robot, last_->linear, last_->angular, gap)
                                    : last_->odom_T_robot;
  estimate.linear = last_->linear;
  estimate.angular = last_->angular;
  estimate.valid = true;
  return estimate;
}

std::unique_ptr<MotionEstimator> make_motion_estimator(MotionSource source) {
  switch (source) {
    case MotionSource::wheel_odometry:
      return std::make_unique<WheelOdometry>();
  }
  throw InputError("make_motion_estimator: unknown motion source");
}

}  // namespace vsnav::navigation
