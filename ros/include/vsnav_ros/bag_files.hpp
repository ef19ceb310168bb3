#pragma once

// Bag files for rosbag, rqt_bag and rviz: `vsnav run --bag FILE.bag` records a simulated mission, `vsnav replay
// FILE.bag` feeds a recorded one (the simulator's or a real robot's) through the navigator offline. This header
// names no ROS type, so that the command line builds without ROS: then both throw InputError saying how to get
// ROS support (apps/vsnav/bag_files_without_ros.cpp); with ROS, ros/src/mission_bag_writer.cpp and bag_replay.cpp,
// on the rosbag code of bag_io.hpp.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vsnav/navigation/navigator_config.hpp"
#include "vsnav/navigation/route_teacher.hpp"
#include "vsnav/navigation/sensor_frame.hpp"
#include "vsnav/navigation/tick_report.hpp"
#include "vsnav/report/replay_metrics.hpp"
#include "vsnav/sim/simulation.hpp"
#include "vsnav/sim/scenario.hpp"
#include "vsnav/vision/poster_quad.hpp"
#include "vsnav_ros/bag_io.hpp"

namespace vsnav::ros_adapter {

/// Whether this build can read and write bags (it was configured with ROS found).
bool bag_support_built();

/// Writes a simulated mission to a bag, tick by tick (run_mission's observer): image, camera_info, scan, odom,
/// tf (odom → base_link, and map → odom from the ground truth), tf_static (base_link → laser, camera_optical),
/// cmd_vel, status, markers, the reference image and its corners, the ground truth. Stamps are the simulated
/// time plus kSimulationBagEpoch.
class MissionBagWriter {
 public:
  /// Opens `bag` for writing (replacing it), compressed with `compression`. Throws InputError when it cannot be
  /// written, or when this build has no ROS support.
  MissionBagWriter(const std::filesystem::path& bag, const sim::Scenario& scenario, std::uint64_t seed,
                   const navigation::NavigatorConfig& config, BagCompression compression = BagCompression::lz4);
  ~MissionBagWriter();
  MissionBagWriter(const MissionBagWriter&) = delete;
  MissionBagWriter& operator=(const MissionBagWriter&) = delete;

  void observe(const navigation::TickReport& tick, const sim::GroundTruth& truth, const navigation::SensorFrame& frame);

  /// Finishes the bag (also done by the destructor). Throws InputError when the bag cannot be written.
  void close();

  const std::filesystem::path& path() const { return path_; }

 private:
  struct Impl;
  std::filesystem::path path_;
  std::unique_ptr<Impl> impl_;
};

struct ReplayOptions {
  std::filesystem::path bag;                           //!< the recorded bag
  std::filesystem::path out_dir;                       //!< where the outputs go (created)
  std::optional<std::filesystem::path> reference_image;  //!< the goal's view; default: the bag's reference_image
  std::optional<vision::Quad> reference_corners;       //!< [px] the poster in it; default: the bag's
  navigation::NavigatorConfig config;                  //!< the navigator's configuration
  /// The world the bag was recorded in, its map frame the scenario's world frame: the map, the clearance and
  /// the verdict, and the goal when the bag has none. Without one the odometry frame is the world's.
  std::optional<sim::Scenario> scenario;
  BagTopics topics;                                    //!< where to read
};

/// What a replay did: its metrics.json (report/replay_metrics.hpp) and the files written.
struct ReplaySummary {
  report::ReplayMetrics metrics;
  std::vector<std::filesystem::path> files;  //!< what was written
};

/// Feeds the bag's images, scans and odometry to a navigator in stamp order (one tick per image, with the latest
/// scan and odometry before it; open loop: the robot moved as it was recorded, whatever the navigator says) and
/// writes into out_dir what `vsnav run` writes, as far as a replay knows it: trajectory.csv (the true pose when
/// the bag has a ground truth, else the odometry's), metrics.json, timeseries.png, report.html, map.png and
/// map.svg with a scenario; and commands.csv (time, replayed υ ω, recorded υ ω). The camera comes from
/// camera_info, the mounts from tf_static (base_link → the image's and the scan's frames). Throws InputError for a
/// bag that cannot be read, lacks a topic it needs or a reference, and when this build has no ROS support.
ReplaySummary replay_bag(const ReplayOptions& options);

struct BagTeachOptions {
  std::filesystem::path bag;             //!< recorded while a person drove the route
  /// a folder of image files (.png, .jpg, ...): each one landmark, its picture; its sizes.yaml, if any, gives their
  /// sizes by name (navigation::load_landmark_sizes)
  std::filesystem::path landmarks;
  std::optional<Eigen::Vector2d> landmark_size;  //!< [m] width, height of every landmark sizes.yaml leaves out
  navigation::NavigatorConfig config;    //!< its teach.* and tracker.* teach
  BagTopics topics;                      //!< where to read
};

struct BagTeachResult {
  navigation::Route route;
  std::vector<navigation::TaughtKeyView> taught;  //!< why and from which image, one per key view
  int images = 0;                                  //!< [1] images of the bag given to the teacher
  std::vector<geometry::Pose2> drive;              //!< the odometry given with each of those images
  std::vector<std::string> landmarks;              //!< the landmarks' names (the files' stems), in order
};

/// Teaches a route from a bag (navigation::RouteTeacher): its images, each with the latest odometry recorded
/// before it, and the camera of its camera_info. Throws InputError for a bag that cannot be read or has no
/// camera_info or image, a landmark folder without a readable image, what RouteTeacher refuses, and when this build
/// has no ROS support; ConfigError for a bad sizes.yaml, or one naming a landmark without an image.
BagTeachResult teach_from_bag(const BagTeachOptions& options);

}  // namespace vsnav::ros_adapter
