#include "vsnav/navigation/motion_estimate.hpp"

#include <algorithm>
#include <cmath>

#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/navigation/navigation_parameters.hpp"

namespace vsnav::navigation {

MotionSource motion_source_from_name(std::string_view name, const std::string& key_path) {
  if (name == "odometry") {
    return MotionSource::wheel_odometry;
  }
  if (name == "stereo") {
    return MotionSource::stereo;
  }
  throw ConfigError(key_path, "must be odometry or stereo (got '" + std::string(name) + "')");
}

std::string_view to_string(MotionSource source) {
  switch (source) {
    case MotionSource::wheel_odometry:
      return "odometry";
    case MotionSource::stereo:
      return "stereo";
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

void validate(const StereoMotionParams& params, const std::string& prefix) {
  stereo_motion_parameters().validate(params, prefix);
}

PlanarMotion planar_motion(const Eigen::Isometry3d& a_T_b) {
  const Eigen::Matrix3d rotation = a_T_b.rotation();
  const Eigen::Vector3d translation = a_T_b.translation();
  PlanarMotion motion;
  motion.a_T_b = {translation.x(), translation.y(), std::atan2(rotation(1, 0), rotation(0, 0))};
  motion.vertical = std::abs(translation.z());
  motion.tilt = std::acos(std::clamp(rotation(2, 2), -1.0, 1.0));
  return motion;
}

StereoMotionEstimator::StereoMotionEstimator(const vision::StereoRig& rig, const Eigen::Isometry3d& robot_T_cam,
                                             const StereoMotionParams& params)
    : odometry_(rig, (validate(params, "stereo"), params.odometry)),
      robot_T_cam_(robot_T_cam),
      cam_T_robot_(robot_T_cam.inverse()),
      params_(params) {}

MotionEstimate StereoMotionEstimator::update(const SensorFrame& frame) {
  const MotionEstimate wheels = wheels_.update(frame);
  const bool has_pair = frame.image.has_value() && frame.stereo.has_value();
  const std::optional<vision::StereoMotion> measured =
      has_pair ? odometry_.update(*frame.image, *frame.stereo) : std::nullopt;

  MotionEstimate estimate;
  estimate.stamp = frame.stamp;
  estimate.linear = wheels.linear;
  estimate.angular = wheels.angular;
  if (!odom_T_pair_) {
    // Before the first pair the wheels are all there is; the first pair fixes the odometry frame to theirs.
    estimate.odom_T_robot = wheels.odom_T_robot;
    estimate.valid = wheels.valid || has_pair;
    if (has_pair) {
      odom_T_pair_ = wheels.odom_T_robot;
      wheels_T_pair_ = wheels.odom_T_robot;
      wheels_valid_at_pair_ = wheels.valid;
      pair_stamp_ = frame.stamp;
    }
    return estimate;
  }

  // The wheels' motion since the previous pair: between pairs, and for the pairs the stereo cannot measure.
  const bool wheels_step_known = wheels_valid_at_pair_ && wheels.valid;
  const geometry::Pose2 wheels_step =
      wheels_step_known ? geometry::between(wheels_T_pair_, wheels.odom_T_robot) : geometry::Pose2{};
  estimate.valid = true;
  if (!has_pair) {
    estimate.odom_T_robot = *odom_T_pair_ * wheels_step;
    return estimate;
  }

  std::optional<geometry::Pose2> stereo_step;
  if (measured) {
    const PlanarMotion step = planar_motion(robot_T_cam_ * measured->prev_T_cur * cam_T_robot_);
    bool plausible = step.vertical <= params_.max_vertical_step && step.tilt <= params_.max_tilt_step;
    if (wheels_step_known) {
      plausible = plausible &&
                  (step.a_T_b.translation() - wheels_step.translation()).norm() <= params_.max_wheel_disagreement &&
                  std::abs(geometry::angle_difference(step.a_T_b.theta, wheels_step.theta)) <=
                      params_.max_wheel_disagreement_angle;
    }
    if (plausible) {
      stereo_step = step.a_T_b;
    } else {
      // The visual odometry believes its wrong step, and its next ones would take it back (they are measured
      // from its keyframe): start it again from this pair.
      odometry_.reset();
      odometry_.update(*frame.image, *frame.stereo);
    }
  }
  const geometry::Pose2 step = stereo_step.value_or(wheels_step);
  if (!stereo_step) {
    estimate.fallback = true;
    ++fallbacks_;
  }
  estimate.odom_T_robot = *odom_T_pair_ * step;
  const double interval = frame.stamp - pair_stamp_;
  if (!wheels.valid && interval > 0.0) {
    estimate.linear = step.x / interval;
    estimate.angular = step.theta / interval;
  }
  odom_T_pair_ = estimate.odom_T_robot;
  wheels_T_pair_ = wheels.odom_T_robot;
  wheels_valid_at_pair_ = wheels.valid;
  pair_stamp_ = frame.stamp;
  return estimate;
}

std::unique_ptr<MotionEstimator> make_motion_estimator(MotionSource source, const StereoMotionParams& stereo,
                                                       const MissionTarget& target) {
  switch (source) {
    case MotionSource::wheel_odometry:
      return std::make_unique<WheelOdometry>();
    case MotionSource::stereo:
      if (!target.stereo_baseline) {
        throw ConfigError("navigator.motion",
                          "stereo needs a stereo camera pair, and the robot has none (a scenario gives it with "
                          "sensors: {stereo: {baseline: 0.12}}); use odometry");
      }
      return std::make_unique<StereoMotionEstimator>(vision::StereoRig(target.camera, *target.stereo_baseline),
                                                     target.robot_T_cam, stereo);
  }
  throw InputError("make_motion_estimator: unknown motion source");
}

}  // namespace vsnav::navigation
