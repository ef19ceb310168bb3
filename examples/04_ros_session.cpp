// Example 4 (built when vsnav was built with ROS, find_package(vsnav COMPONENTS ros)): the vsnav_ros node's logic,
// vsnav::ros's NavigatorSession, driven without a ROS master, as a node or a tool of your own would drive it from
// its callbacks. The camera sees a plain wall: the poster of the reference image is not in view, so the navigator
// turns on the spot to search for it (search.turn_rate, 0.3 rad/s); then the odometry stops coming and the session
// commands zero velocity and says why. Compiled as C++17, like every file that includes ROS 1's headers.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <vsnav_ros/navigator_session.hpp>

int main() {
  namespace ros_adapter = vsnav::ros_adapter;

  // The reference: the camera's view at the goal, a poster of random grey blocks on a plain wall.
  cv::Mat reference(480, 640, CV_8UC1, cv::Scalar(128));
  cv::RNG rng(3);
  for (int y = 120; y < 360; y += 16) {
    for (int x = 160; x < 480; x += 16) {
      reference(cv::Rect(x, y, 16, 16)).setTo(cv::Scalar(rng.uniform(0, 256)));
    }
  }
  const std::filesystem::path reference_file = std::filesystem::temp_directory_path() / "vsnav_example_reference.png";
  cv::imwrite(reference_file.string(), reference);

  ros_adapter::NodeParameters parameters;  // the node's ~parameters, with its defaults for the mounts
  parameters.reference_image = reference_file.string();
  parameters.reference_corners = {160, 120, 480, 120, 480, 360, 160, 360};
  ros_adapter::NavigatorSession session(parameters);
  session.on_camera(vsnav::geometry::PinholeCamera({554.3, 554.3, 320.0, 240.0, 0.0}, 640, 480));

  const cv::Mat wall(480, 640, CV_8UC1, cv::Scalar(100));
  std::optional<ros_adapter::SessionOutput> output;
  for (int frame = 0; frame < 30; ++frame) {
    const double t = 100.0 + frame / 15.0;  // [s] the messages' stamps: 15 Hz camera, 2 s
    vsnav::laser::LaserScan scan;           // 5 m free all round
    scan.stamp = t;
    scan.angle_min = -2.0;
    scan.angle_increment = 4.0 / 359.0;
    scan.range_min = 0.02;
    scan.range_max = 30.0;
    scan.ranges.assign(360, 5.0);
    session.on_scan(scan);
    if (frame < 20) {  // the base stops publishing odometry after 20 frames
      vsnav::navigation::OdometryReading odometry;
      odometry.stamp = t;
      session.on_odometry(odometry);
    }
    output = session.on_image(wall, t, t);
    if (output && (frame == 19 || frame == 29)) {
      std::cout << "t = " << t << " s: cmd_vel v = " << output->command.linear
                << " m/s, omega = " << output->command.angular << " rad/s\n  ~status " << output->status << "\n";
    }
    if (frame == 19 && !(output && std::abs(output->command.angular - 0.3) < 1e-9)) {
      std::cerr << "expected the search turn at 0.3 rad/s\n";
      return EXIT_FAILURE;
    }
  }
  std::filesystem::remove(reference_file);
  if (!output || output->command.angular != 0.0 || output->command.linear != 0.0) {
    std::cerr << "expected zero velocity on stale odometry\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
