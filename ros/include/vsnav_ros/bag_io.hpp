#pragma once

// rosbag's C++ API behind vsnav types: writing a mission's ticks, reading a recorded bag's sensors. C++17 header
// and source (ROS 1's headers do not compile as C++20); bag_files.hpp builds the commands' features on it.

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>

#include "vsnav/error.hpp"
#include "vsnav/geometry/pinhole_camera.hpp"
#include "vsnav/laser/laser_scan.hpp"
#include "vsnav/navigation/mission_target.hpp"
#include "vsnav/navigation/route.hpp"
#include "vsnav/navigation/sensor_frame.hpp"
#include "vsnav/navigation/tick_report.hpp"
#include "vsnav/sim/simulation.hpp"
#include "vsnav/vision/poster_quad.hpp"
#include "vsnav_ros/static_transforms.hpp"
#include "vsnav_ros/tick_drawing.hpp"

namespace vsnav::ros_adapter {

/// The topics and frames of a vsnav bag; the node's default topic names are the same.
struct BagTopics {
  std::string image = "/camera/image_raw";            //!< sensor_msgs/Image (mono8 when vsnav writes it)
  std::string camera_info = "/camera/camera_info";    //!< sensor_msgs/CameraInfo
  std::string scan = "/scan";                         //!< sensor_msgs/LaserScan
  std::string odom = "/odom";                         //!< nav_msgs/Odometry, odom → base_link
  std::string cmd_vel = "/cmd_vel";                   //!< geometry_msgs/Twist the navigator commanded
  std::string status = "/vsnav/status";               //!< std_msgs/String, one JSON object per tick
  std::string markers = "/vsnav/markers";             //!< visualization_msgs/MarkerArray
  std::string reference_image = "/vsnav/reference_image";      //!< sensor_msgs/Image: the view at the goal
  std::string reference_corners = "/vsnav/reference_corners";  //!< geometry_msgs/PolygonStamped [px], its poster
  /// std_msgs/String, once for a route: JSON `{"key_views": [{"landmark", "corners" [px], "landmark_size" [m] or
  /// null, "from_previous": {"x", "y" [m], "heading" [rad]}}, ...]}` (the route.yaml of docs/navigation.md)
  std::string route = "/vsnav/route";
  std::string route_images = "/vsnav/route/key_images";  //!< sensor_msgs/Image per key view, header.seq its index
  std::string ground_truth = "/ground_truth/odom";    //!< nav_msgs/Odometry, map → base_link (simulation, mocap)
  std::string ground_truth_goal = "/ground_truth/goal";  //!< geometry_msgs/PoseStamped in map: the true goal
  std::string base_frame = "base_link";
  std::string odom_frame = "odom";
  std::string map_frame = "map";
  std::string laser_frame = "laser";
  std::string camera_body_frame = "camera_link";  //!< the camera's body (x forward, z up), on base_link
  std::string camera_frame = "camera_optical";    //!< its optical frame (z forward, x right, y down), on camera_link
};

/// How rosbag compresses a bag's chunks: lz4 is fast and halves a mission bag, bz2 is smaller and slower
/// (docs/ros.md has the numbers). rosbag, rqt_bag and `vsnav replay` read all three.
enum class BagCompression { none, lz4, bz2 };

/// The compression of a name: "none", "lz4", "bz2"; InputError for another.
inline BagCompression bag_compression_named(const std::string& name) {
  if (name == "none") {
    return BagCompression::none;
  }
  if (name == "lz4") {
    return BagCompression::lz4;
  }
  if (name == "bz2") {
    return BagCompression::bz2;
  }
  throw InputError("--bag-compression: '" + name + "' is none of lz4, bz2, none");
}

/// [s] bag time of simulated time 0: rosbag refuses messages at time 0, and stamp 0 means "no stamp" in ROS.
inline constexpr double kSimulationBagEpoch = 1.0;

/// Writes a mission tick by tick.
class BagTickWriter {
 public:
  /// Opens `bag` for writing (replacing it), its chunks compressed with `compression`; throws InputError when it
  /// cannot.
  BagTickWriter(const std::filesystem::path& bag, const BagTopics& topics, BagCompression compression);
  ~BagTickWriter();
  BagTickWriter(const BagTickWriter&) = delete;
  BagTickWriter& operator=(const BagTickWriter&) = delete;

  /// At `stamp` [bag time]: tf_static (base_link → camera_link → camera optical frame, as a robot's URDF has them,
  /// and base_link → laser at `laser_height` [m]),
  /// the reference image and its corners, the true goal `map_T_goal`, and the `route` repeated, if any.
  void write_mission_start(const navigation::MissionTarget& target, double laser_height,
                           const geometry::Pose2& map_T_goal, double stamp,
                           const std::optional<navigation::Route>& route = std::nullopt);

  /// One tick at simulated time frame.stamp (bag time + `epoch`): image and camera_info, scan, odom, tf (odom →
  /// base_link; map → odom from the ground truth), the ground truth, cmd_vel, `status` and the markers.
  void write_tick(const navigation::TickReport& tick, const TickDrawing& drawing, const std::string& status,
                  const sim::GroundTruth& truth, const navigation::SensorFrame& frame,
                  const geometry::PinholeCamera& camera, double epoch);

  void close();  //!< throws InputError when the bag cannot be finished

 private:
  struct Impl;
  std::filesystem::path path_;
  std::unique_ptr<Impl> impl_;
};

/// What a replay needs before its first tick, from one pass over a bag.
struct BagContents {
  std::optional<geometry::PinholeCamera> camera;          //!< the first camera_info's
  std::string image_frame;                                //!< the images' frame_id
  std::string scan_frame;                                 //!< the scans' frame_id
  StaticTransforms static_transforms;                     //!< every /tf_static transform (the mounts)
  cv::Mat reference_image;                                //!< empty when the bag has none
  std::optional<vision::Quad> reference_corners;          //!< [px]
  std::map<double, navigation::Command> commands;         //!< recorded cmd_vel by bag time [s]
  std::optional<geometry::Pose2> map_T_goal;              //!< the true goal, when the bag has one
  std::optional<navigation::Route> route;                 //!< the route repeated, when the bag has one
};

/// Throws InputError when the bag cannot be read, or its route is not whole (an image missing, a bad key view).
BagContents read_bag_contents(const std::filesystem::path& bag, const BagTopics& topics);

/// One sensor message of a bag, in bag-time order.
struct BagSensorMessage {
  enum class Kind { scan, odometry, image, ground_truth };
  Kind kind = Kind::image;
  double bag_time = 0.0;                 //!< [s] when it was recorded
  laser::LaserScan scan;                 //!< kind scan
  navigation::OdometryReading odometry;  //!< kind odometry, and kind ground_truth (the true pose in map)
  cv::Mat image;                         //!< kind image: 8-bit grey
  double image_stamp = 0.0;              //!< [s] kind image: its header stamp
};

/// Calls `visit` for every scan, odometry, image and ground-truth message in bag-time order until it returns false.
/// Throws
/// InputError for a bag that cannot be read or a message that cannot be converted (naming its topic and time).
void for_each_sensor_message(const std::filesystem::path& bag, const BagTopics& topics,
                             const std::function<bool(const BagSensorMessage&)>& visit);

}  // namespace vsnav::ros_adapter
