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
#include "vsnav/navigation/sensor_frame.hpp"
#include "vsnav/navigation/tick_report.hpp"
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
  /// Opens `bag` for writing (replacing it). Throws InputError when it cannot be written, or when this build has
  /// no ROS support.
  MissionBagWriter(const std::filesystem::path& bag, const sim::Scenario& scenario, std::uint64_t seed,
                   const navigation::NavigatorConfig& config);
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
  BagTopics topics;                                    //!< where to read
};

/// What a replay did, for the console.
struct ReplaySummary {
  int ticks = 0;                   //!< navigator ticks (one per image)
  double duration_s = 0.0;         //!< [s] from the first image to the last
  int recorded_commands = 0;       //!< cmd_vel messages in the bag at a tick's stamp
  double max_linear_difference = 0.0;   //!< [m/s] largest |υ_replay − υ_recorded| over those
  double max_angular_difference = 0.0;  //!< [rad/s] largest |ω_replay − ω_recorded| over those
  std::vector<std::pair<double, std::string>> behaviors;  //!< (t [s], name) at every change
  std::string final_state;         //!< the navigator's mission state at the end
  std::vector<std::filesystem::path> files;  //!< what was written
};

/// Feeds the bag's images, scans and odometry to a navigator in stamp order (one tick per image, with the latest
/// scan and odometry before it; open loop: the robot moved as it was recorded, whatever the navigator says) and
/// writes into out_dir: trajectory.csv (the pose is the bag's odometry, the only pose a robot knows),
/// timeseries.png, commands.csv (time, replayed υ ω, recorded υ ω) and replay.json. The camera comes from
/// camera_info, the mounts from tf_static (base_link → the image's and the scan's frames). Throws InputError for a
/// bag that cannot be read, lacks a topic it needs or a reference, and when this build has no ROS support.
ReplaySummary replay_bag(const ReplayOptions& options);

}  // namespace vsnav::ros_adapter
