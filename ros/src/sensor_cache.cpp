#include "vsnav_ros/sensor_cache.hpp"

#include <cmath>
#include <cstdio>

#include "vsnav/error.hpp"
#include "vsnav/parameter_checks.hpp"

namespace vsnav::ros_adapter {

namespace {

std::string seconds(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.2f s", value);
  return text;
}

// "laser scan 0.52 s old (limit 0.35 s)", or empty when `age` is within `limit`.
std::string age_problem(const char* what, double age, double limit) {
  if (age <= limit) {
    return "";
  }
  return std::string(what) + " " + seconds(age) + " old (limit " + seconds(limit) + ")";
}

}  // namespace

void validate(const FreshnessLimits& limits) {
  require_positive(limits.laser_timeout, "", "~laser_timeout", "s");
  require_positive(limits.odom_timeout, "", "~odom_timeout", "s");
  require_positive(limits.image_timeout, "", "~image_timeout", "s");
}

SensorCache::SensorCache(const FreshnessLimits& limits) : limits_(limits) { validate(limits_); }

std::optional<navigation::SensorFrame> SensorCache::frame_for_image(const cv::Mat& grey, double stamp) {
  if (!std::isfinite(stamp) || (last_image_stamp_ && stamp <= *last_image_stamp_)) {
    return std::nullopt;
  }
  last_image_stamp_ = stamp;
  navigation::SensorFrame frame;
  frame.stamp = stamp;
  frame.image = grey;
  if (scan_is_new_) {
    frame.scan = scan_;
  }
  if (odom_is_new_) {
    frame.odom = odom_;
  }
  scan_is_new_ = false;
  odom_is_new_ = false;
  return frame;
}

std::string SensorCache::stale_data(double stamp) const {
  std::string problems;
  const auto add = [&problems](const std::string& problem) {
    if (!problem.empty()) {
      problems += (problems.empty() ? "" : "; ") + problem;
    }
  };
  add(scan_ ? age_problem("laser scan", stamp - scan_->stamp, limits_.laser_timeout) : "no laser scan received");
  add(odom_ ? age_problem("odometry", stamp - odom_->stamp, limits_.odom_timeout) : "no odometry received");
  return problems;
}

std::string SensorCache::missing_images(double now) const {
  if (!last_image_received_) {
    return "no camera image received";
  }
  return age_problem("last camera image", now - *last_image_received_, limits_.image_timeout);
}

void SensorCache::reset() {
  scan_.reset();
  odom_.reset();
  scan_is_new_ = false;
  odom_is_new_ = false;
  last_image_stamp_.reset();
  last_image_received_.reset();
}

}  // namespace vsnav::ros_adapter
