// MissionBagWriter (bag_files.hpp): a simulated mission into a bag through BagTickWriter (bag_io.hpp).

#include "vsnav/experiments/mission.hpp"
#include "vsnav_ros/bag_files.hpp"
#include "vsnav_ros/status_json.hpp"

namespace vsnav::ros_adapter {

bool bag_support_built() { return true; }

struct MissionBagWriter::Impl {
  BagTickWriter writer;
  navigation::MissionTarget target;
  DrawingSettings drawing;
  double laser_height = 0.0;
  geometry::Pose2 world_T_goal;
  std::optional<navigation::Route> route;  // the route run_mission repeats, if any
  bool started = false;

  Impl(const std::filesystem::path& bag, const sim::Scenario& scenario, std::uint64_t seed,
       const navigation::NavigatorConfig& config, BagCompression compression)
      : writer(bag, BagTopics{}, compression),
        // The target run_mission gives the navigator: the noise-free view at the goal and the poster's corners.
        target(experiments::mission_target(sim::Simulation(scenario, seed))),
        drawing(drawing_settings(config)),
        laser_height(scenario.sensors.laser.mount.z),
        world_T_goal(scenario.mission.goal) {
    if (experiments::is_route(scenario)) {
      route = experiments::scenario_route(sim::Simulation(scenario, seed));
    }
  }
};

MissionBagWriter::MissionBagWriter(const std::filesystem::path& bag, const sim::Scenario& scenario,
                                   std::uint64_t seed, const navigation::NavigatorConfig& config,
                                   BagCompression compression)
    : path_(bag) {
  if (bag.has_parent_path()) {
    std::error_code ignored;  // a folder that cannot be made shows as a bag that cannot be written
    std::filesystem::create_directories(bag.parent_path(), ignored);
  }
  impl_ = std::make_unique<Impl>(bag, scenario, seed, config, compression);
}

MissionBagWriter::~MissionBagWriter() = default;

void MissionBagWriter::observe(const navigation::TickReport& tick, const sim::GroundTruth& truth,
                               const navigation::SensorFrame& frame) {
  Impl& s = *impl_;
  if (!s.started) {
    s.writer.write_mission_start(s.target, s.laser_height, s.world_T_goal, frame.stamp + kSimulationBagEpoch,
                                 s.route);
    s.started = true;
  }
  s.writer.write_tick(tick, tick_drawing(tick, s.drawing), tick_status_json(tick, "running", ""), truth, frame,
                      s.target.camera, kSimulationBagEpoch);
}

void MissionBagWriter::close() { impl_->writer.close(); }

}  // namespace vsnav::ros_adapter
