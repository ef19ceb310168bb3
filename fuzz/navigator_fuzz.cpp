// Navigator::step (navigation/navigator.hpp) fed arbitrary sequences of SensorFrames: stamps that jump,
// stand still or go backwards, NaN and ±inf everywhere, scans with no beams, 10⁵ beams or absurd
// headers, images of odd sizes, depths and channel counts (or the reference view itself, so that the
// tracker and ESM run), odometry that jumps. Each step returns a TickReport whose command is finite, or
// throws the InputError the header documents; anything else is a crash.

#include <fuzzer/FuzzedDataProvider.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <opencv2/core.hpp>

#include "fuzzed_numbers.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/se3.hpp"
#include "vsnav/navigation/navigator.hpp"
#include "vsnav/vision/synthetic_views.hpp"

namespace {

using vsnav::fuzz::any_number;
using vsnav::navigation::MissionTarget;
using vsnav::navigation::SensorFrame;

// A small camera (160 × 120, 60° wide) so that each tick's vision runs fast; the poster fills its middle.
const MissionTarget& target() {
  static const MissionTarget instance = [] {
    MissionTarget t;
    t.camera = vsnav::geometry::PinholeCamera::from_horizontal_fov(160, 120, 1.0471975511965976);
    t.reference_image = cv::Mat(120, 160, CV_8UC1, cv::Scalar(128));
    vsnav::vision::procedural_poster(96, 72, 7).copyTo(t.reference_image(cv::Rect(32, 24, 96, 72)));
    t.reference_corners = {Eigen::Vector2d(32, 24), Eigen::Vector2d(128, 24), Eigen::Vector2d(128, 96),
                           Eigen::Vector2d(32, 96)};
    t.robot_T_cam = vsnav::geometry::robot_T_cam(0.1, 0.0, 0.9);
    t.robot_T_laser = {0.15, 0.0, 0.0};
    return t;
  }();
  return instance;
}

// The default configuration, or one with a lighter detector (two reference scales, no far-range search). Each
// is built once per process and restarted for every input (Navigator::restart: a new mission that behaves as a
// newly built navigator, keeping the reference model, whose construction was most of an input's time).
vsnav::navigation::Navigator& navigator(bool default_detector) {
  static vsnav::navigation::Navigator with_default_detector(vsnav::navigation::NavigatorConfig{}, target());
  static vsnav::navigation::Navigator with_light_detector = [] {
    vsnav::navigation::NavigatorConfig config;
    config.tracker.detector.reference_scales = {1.0, 0.5};
    config.tracker.detector.far_search.enabled = false;
    return vsnav::navigation::Navigator(config, target());
  }();
  auto& chosen = default_detector ? with_default_detector : with_light_detector;
  chosen.restart();
  return chosen;
}

cv::Mat any_image(FuzzedDataProvider& input) {
  switch (input.ConsumeIntegralInRange<int>(0, 3)) {
    case 0:
      return target().reference_image.clone();
    case 1: {  // the reference view shifted: the tracker follows it, ESM iterates
      cv::Mat shifted(target().reference_image.size(), CV_8UC1, cv::Scalar(input.ConsumeIntegral<std::uint8_t>()));
      const int dx = input.ConsumeIntegralInRange<int>(-40, 40);
      const int dy = input.ConsumeIntegralInRange<int>(-30, 30);
      const cv::Rect from(std::max(0, -dx), std::max(0, -dy), 160 - std::abs(dx), 120 - std::abs(dy));
      target().reference_image(from).copyTo(shifted(cv::Rect(std::max(0, dx), std::max(0, dy), from.width, from.height)));
      return shifted;
    }
    default: {  // any size, depth and channel count, pixels from the input
      static const std::array<int, 8> types{CV_8UC1, CV_8UC3, CV_8UC4, CV_16UC1, CV_32FC1, CV_64FC1, CV_8SC1, CV_8UC2};
      const int rows = input.ConsumeBool() ? 120 : input.ConsumeIntegralInRange<int>(0, 300);
      const int cols = input.ConsumeBool() ? 160 : input.ConsumeIntegralInRange<int>(0, 300);
      cv::Mat image(rows, cols, types[input.ConsumeIntegralInRange<std::size_t>(0, types.size() - 1)]);
      const auto bytes = input.ConsumeBytes<std::uint8_t>(input.ConsumeIntegralInRange<std::size_t>(0, 4096));
      // The pixels are the bytes repeated, copied in doubling blocks: a byte loop here (instrumented, like all of
      // the harness) cost more than the navigator's tick.
      const std::size_t total = image.total() * image.elemSize();
      if (bytes.empty()) {
        image.setTo(cv::Scalar::all(0));
      } else if (total > 0) {
        std::memcpy(image.data, bytes.data(), std::min(total, bytes.size()));
        for (std::size_t filled = bytes.size(); filled < total; filled *= 2) {
          std::memcpy(image.data + filled, image.data, std::min(filled, total - filled));
        }
      }
      return image;
    }
  }
}

vsnav::laser::LaserScan any_scan(FuzzedDataProvider& input, double stamp) {
  vsnav::laser::LaserScan scan;
  const bool ordinary_header = input.ConsumeBool();
  scan.stamp = input.ConsumeBool() ? stamp : any_number(input, stamp);
  scan.angle_min = ordinary_header ? -2.0943951023931953 : any_number(input, 2.0);
  scan.angle_increment = ordinary_header ? 4.1887902047863905 / 681.0 : any_number(input, 0.006);
  scan.range_min = ordinary_header ? 0.02 : any_number(input, 0.02);
  scan.range_max = ordinary_header ? 5.0 : any_number(input, 5.0);
  std::size_t beams = 682;
  switch (input.ConsumeIntegralInRange<int>(0, 3)) {
    case 0:
      beams = 0;
      break;
    case 1:
      beams = input.ConsumeIntegralInRange<std::size_t>(1, 2000);
      break;
    case 2:  // huge: 50× a real scanner's, enough for anything quadratic in the beams to hang (10¹⁰ steps); 10⁶
             // beams would add nothing but 8 MB of page faults per scan, which were most of an input's time
      beams = input.ConsumeBool() ? 100'000 : 682;
      break;
    default:
      break;
  }
  const double fill = any_number(input, 3.0);
  scan.ranges.assign(beams, fill);
  for (int k = input.ConsumeIntegralInRange<int>(0, 64); k > 0 && !scan.ranges.empty(); --k) {
    scan.ranges[input.ConsumeIntegralInRange<std::size_t>(0, scan.ranges.size() - 1)] = any_number(input, 2.0);
  }
  return scan;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider input(data, size);
  vsnav::navigation::Navigator& navigator = ::navigator(input.ConsumeBool());
  double stamp = 0.0;
  vsnav::geometry::Pose2 odom_T_robot;
  for (int tick = 0; tick < 24 && input.remaining_bytes() > 0; ++tick) {
    SensorFrame frame;
    stamp = input.ConsumeIntegralInRange<int>(0, 7) == 0 ? any_number(input, 1.0) : stamp + 1.0 / 15.0;
    frame.stamp = stamp;
    if (input.ConsumeBool()) {
      frame.image = any_image(input);
      if (input.ConsumeIntegralInRange<int>(0, 7) == 0) {
        frame.stereo = any_image(input);
      }
    }
    if (input.ConsumeIntegralInRange<int>(0, 3) != 0) {
      frame.scan = any_scan(input, stamp);
    }
    if (input.ConsumeIntegralInRange<int>(0, 3) != 0) {
      if (input.ConsumeIntegralInRange<int>(0, 7) == 0) {  // a jump (slip, a reset, garbage)
        odom_T_robot = {any_number(input, 10.0), any_number(input, 10.0), any_number(input, 3.0)};
      }
      frame.odom = vsnav::navigation::OdometryReading{input.ConsumeBool() ? stamp : any_number(input, stamp),
                                                      odom_T_robot, any_number(input, 0.5), any_number(input, 1.0)};
    }
    try {
      const auto report = navigator.step(frame);
      if (!std::isfinite(report.command.linear) || !std::isfinite(report.command.angular)) {
        std::abort();  // a non-finite velocity command would reach the motors
      }
    } catch (const vsnav::InputError&) {
    }
  }
  return 0;
}
