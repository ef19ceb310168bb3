// The ROS node's inputs (ros/, docs/ros.md): sequences of sensor_msgs/LaserScan, Image, CameraInfo,
// nav_msgs/Odometry and tf2_msgs/TFMessage with any field values (NaN and ±inf, sizes and steps that do not
// match the data, unknown encodings, zero or huge image sizes, negative angle increments, quaternions of any
// length, frames that loop), converted as the node's callbacks convert them (message_conversions.hpp), then
// handed to the node's SensorCache, which joins them into the navigator's SensorFrames, and the transforms to
// StaticTransforms as the bag replay does. A conversion may refuse a message only with InputError (the node logs
// it and keeps what it had), and every SensorFrame the cache builds must pass Navigator::step's checks.
//
// The messages are built field by field from the bytes, not deserialized: roscpp's deserializer, which is not
// vsnav's, allocates an array's declared length before it checks the buffer, so raw bytes would mostly fuzz it.
//
// C++17, like every file that includes ROS 1's headers (ros/CMakeLists.txt says why).

#include <fuzzer/FuzzedDataProvider.h>

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "fuzzed_numbers.hpp"
#include "vsnav/error.hpp"
#include "vsnav/laser/laser_scan.hpp"
#include "vsnav_ros/message_conversions.hpp"
#include "vsnav_ros/sensor_cache.hpp"
#include "vsnav_ros/static_transforms.hpp"

namespace {

using vsnav::fuzz::any_number;
using namespace vsnav::ros_adapter;

void require(bool condition) {
  if (!condition) {
    std::abort();
  }
}

std::string any_frame(FuzzedDataProvider& input) {
  static const std::array<const char*, 6> frames{"base_link", "base_footprint", "camera_link", "camera_optical",
                                                 "laser", ""};
  return input.ConsumeBool() ? frames[input.ConsumeIntegralInRange<std::size_t>(0, frames.size() - 1)]
                             : input.ConsumeRandomLengthString(12);
}

// Stamps mostly move forward from `clock`, sometimes stand still, jump or go back (ROS time is unsigned).
ros::Time any_stamp(FuzzedDataProvider& input, double& clock) {
  switch (input.ConsumeIntegralInRange<int>(0, 7)) {
    case 0:
      return ros::Time(input.ConsumeIntegral<std::uint32_t>(), input.ConsumeIntegralInRange<std::uint32_t>(0, 999999999));
    case 1:
      clock = std::max(0.0, clock - input.ConsumeFloatingPointInRange<double>(0.0, 5.0));
      break;
    case 2:
      break;
    default:
      clock += input.ConsumeFloatingPointInRange<double>(0.0, 0.2);
  }
  return ros::Time(clock);
}

sensor_msgs::LaserScan any_scan(FuzzedDataProvider& input, double& clock) {
  sensor_msgs::LaserScan scan;
  scan.header.stamp = any_stamp(input, clock);
  scan.header.frame_id = any_frame(input);
  const bool clockwise = input.ConsumeBool();
  scan.angle_min = static_cast<float>(any_number(input, clockwise ? 2.0 : -2.0));
  scan.angle_max = static_cast<float>(any_number(input, clockwise ? -2.0 : 2.0));
  scan.angle_increment = static_cast<float>(any_number(input, clockwise ? -0.01 : 0.01));
  scan.time_increment = static_cast<float>(any_number(input, 1e-4));
  scan.scan_time = static_cast<float>(any_number(input, 0.1));
  scan.range_min = static_cast<float>(any_number(input, 0.02));
  scan.range_max = static_cast<float>(any_number(input, 30.0));
  scan.ranges.resize(input.ConsumeIntegralInRange<std::size_t>(0, input.ConsumeBool() ? 4 : 2000));
  for (float& range : scan.ranges) {
    range = input.ConsumeBool() ? 2.0F : static_cast<float>(any_number(input, 5.0));
  }
  if (input.ConsumeBool()) {
    scan.intensities.assign(input.ConsumeIntegralInRange<std::size_t>(0, scan.ranges.size() + 2), 100.0F);
  }
  return scan;
}

sensor_msgs::Image any_image(FuzzedDataProvider& input, double& clock) {
  static const std::array<const char*, 8> encodings{"mono8", "8UC1", "bgr8", "rgb8", "bgra8", "rgba8", "mono16", ""};
  sensor_msgs::Image image;
  image.header.stamp = any_stamp(input, clock);
  image.header.frame_id = any_frame(input);
  image.encoding = input.ConsumeBool() ? encodings[input.ConsumeIntegralInRange<std::size_t>(0, encodings.size() - 1)]
                                       : input.ConsumeRandomLengthString(10);
  const bool huge = input.ConsumeIntegralInRange<int>(0, 15) == 0;
  image.width = huge ? input.ConsumeIntegral<std::uint32_t>() : input.ConsumeIntegralInRange<std::uint32_t>(0, 96);
  image.height = huge ? input.ConsumeIntegral<std::uint32_t>() : input.ConsumeIntegralInRange<std::uint32_t>(0, 72);
  const std::uint32_t channels = input.ConsumeIntegralInRange<std::uint32_t>(1, 4);
  image.step = input.ConsumeBool() ? image.width * channels : input.ConsumeIntegral<std::uint32_t>();
  image.is_bigendian = input.ConsumeIntegral<std::uint8_t>();
  // The data a matching image needs, give or take a few bytes, within a bound (a huge size's data is never sent).
  const std::size_t wanted = std::min<std::size_t>(static_cast<std::size_t>(image.step) * image.height, 1 << 16);
  const std::size_t size = input.ConsumeBool() ? wanted : input.ConsumeIntegralInRange<std::size_t>(0, wanted + 8);
  image.data.resize(size, input.ConsumeIntegral<std::uint8_t>());
  return image;
}

sensor_msgs::CameraInfo any_camera_info(FuzzedDataProvider& input, double& clock) {
  sensor_msgs::CameraInfo info;
  info.header.stamp = any_stamp(input, clock);
  const bool huge = input.ConsumeIntegralInRange<int>(0, 7) == 0;
  info.width = huge ? input.ConsumeIntegral<std::uint32_t>() : input.ConsumeIntegralInRange<std::uint32_t>(0, 96);
  info.height = huge ? input.ConsumeIntegral<std::uint32_t>() : input.ConsumeIntegralInRange<std::uint32_t>(0, 72);
  const double focal = 80.0;
  info.K = {any_number(input, focal), any_number(input, 0.0), any_number(input, 48.0), 0.0, any_number(input, focal),
            any_number(input, 36.0), 0.0, 0.0, 1.0};
  if (input.ConsumeBool()) {
    info.P = {any_number(input, focal), any_number(input, 0.0), any_number(input, 48.0), 0.0, 0.0,
              any_number(input, focal), any_number(input, 36.0), 0.0, 0.0, 0.0, 1.0, 0.0};
  }
  return info;
}

nav_msgs::Odometry any_odometry(FuzzedDataProvider& input, double& clock) {
  nav_msgs::Odometry odometry;
  odometry.header.stamp = any_stamp(input, clock);
  odometry.pose.pose.position.x = any_number(input, 3.0);
  odometry.pose.pose.position.y = any_number(input, 3.0);
  odometry.pose.pose.orientation.x = input.ConsumeBool() ? 0.0 : any_number(input, 0.5);
  odometry.pose.pose.orientation.y = input.ConsumeBool() ? 0.0 : any_number(input, 0.5);
  odometry.pose.pose.orientation.z = any_number(input, 0.5);
  odometry.pose.pose.orientation.w = any_number(input, 0.8);
  odometry.twist.twist.linear.x = any_number(input, 0.3);
  odometry.twist.twist.angular.z = any_number(input, 0.5);
  return odometry;
}

void any_transforms(FuzzedDataProvider& input, StaticTransforms& transforms) {
  const int count = input.ConsumeIntegralInRange<int>(0, 8);
  for (int i = 0; i < count; ++i) {
    geometry_msgs::TransformStamped t;
    t.header.frame_id = any_frame(input);
    t.child_frame_id = any_frame(input);
    t.transform.translation.x = any_number(input, 0.2);
    t.transform.translation.y = any_number(input, 0.2);
    t.transform.translation.z = any_number(input, 0.5);
    t.transform.rotation.x = any_number(input, 0.5);
    t.transform.rotation.y = any_number(input, 0.5);
    t.transform.rotation.z = any_number(input, 0.5);
    t.transform.rotation.w = any_number(input, 0.5);
    transforms.set(t.header.frame_id, t.child_frame_id, transform_of(t));  // as bag_io.cpp reads /tf_static
  }
  (void)transforms.lookup(any_frame(input), any_frame(input));
  (void)transforms.chain(any_frame(input));
}

// A SensorFrame the cache built from converted messages passes what Navigator::step checks of its sensors
// (navigator.cpp): a finite, increasing stamp, an 8-bit grey image, a valid scan, finite odometry.
void check_frame(const vsnav::navigation::SensorFrame& frame, double previous_stamp) {
  require(std::isfinite(frame.stamp) && frame.stamp > previous_stamp);
  require(frame.image && !frame.image->empty() && frame.image->type() == CV_8UC1);
  if (frame.scan) {
    try {
      vsnav::laser::validate(*frame.scan);
    } catch (const vsnav::InputError&) {
      std::abort();  // the conversion let through a scan the navigator refuses
    }
  }
  if (frame.odom) {
    const auto& odom = *frame.odom;
    require(std::isfinite(odom.odom_T_robot.x) && std::isfinite(odom.odom_T_robot.y) &&
            std::isfinite(odom.odom_T_robot.theta) && std::isfinite(odom.linear) && std::isfinite(odom.angular));
  }
}

void one_message(FuzzedDataProvider& input, double& clock, double& now, SensorCache& cache,
                 StaticTransforms& transforms) {
  now += input.ConsumeFloatingPointInRange<double>(0.0, 0.3);
  switch (input.ConsumeIntegralInRange<int>(0, 6)) {
    case 0:
      cache.add_scan(from_message(any_scan(input, clock)));
      return;
    case 1: {
      const sensor_msgs::Image message = any_image(input, clock);
      const cv::Mat grey = grey_image(message);
      require(!grey.empty() && grey.type() == CV_8UC1 && grey.cols == static_cast<int>(message.width) &&
              grey.rows == static_cast<int>(message.height));
      cache.image_received(now);
      const double stamp = message.header.stamp.toSec();
      const double previous_stamp = cache.last_image_stamp().value_or(-1.0);
      if (const auto frame = cache.frame_for_image(grey, stamp)) {
        check_frame(*frame, previous_stamp);
        (void)cache.stale_data(stamp);
      }
      return;
    }
    case 2: {
      const vsnav::geometry::PinholeCamera camera = camera_from_info(any_camera_info(input, clock));
      require(camera.width() > 0 && camera.height() > 0);
      return;
    }
    case 3:
      cache.add_odometry(from_message(any_odometry(input, clock)));
      return;
    case 4:
      any_transforms(input, transforms);
      return;
    case 5:
      (void)cache.missing_images(now);
      return;
    default:
      cache.reset();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider input(data, size);
  SensorCache cache(FreshnessLimits{});
  StaticTransforms transforms;
  double clock = 100.0;  // [s] the sensors' stamps
  double now = 100.0;    // [s] the node's ROS clock
  for (int message = 0; message < 32 && input.remaining_bytes() > 0; ++message) {
    try {
      one_message(input, clock, now, cache, transforms);
    } catch (const vsnav::InputError&) {
      // The node logs the message and keeps what it had (navigator_node.cpp).
    }
  }
  return 0;
}
