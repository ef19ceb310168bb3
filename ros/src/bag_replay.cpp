// replay_bag (bag_files.hpp): a recorded bag through the navigator, open loop, on the reader of bag_io.hpp.

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "vsnav/error.hpp"
#include "vsnav/experiments/mission_recorder.hpp"
#include "vsnav/navigation/navigator.hpp"
#include "vsnav/report/mission_plot.hpp"
#include "vsnav/report/trajectory_csv.hpp"
#include "vsnav/vision/image_io.hpp"
#include "vsnav_ros/bag_files.hpp"
#include "vsnav_ros/sensor_cache.hpp"

namespace vsnav::ros_adapter {

namespace {

navigation::MissionTarget replay_target(const ReplayOptions& options, const BagContents& contents) {
  const std::string bag = options.bag.string();
  if (!contents.camera) {
    throw InputError("replay: '" + bag + "' has no camera_info on " + options.topics.camera_info);
  }
  navigation::MissionTarget target;
  target.camera = *contents.camera;
  if (options.reference_image) {
    if (!options.reference_corners) {
      throw InputError("replay: --reference needs --corners x1,y1,...,x4,y4 (the poster's corners in it)");
    }
    target.reference_image = vision::load_grey_image(options.reference_image->string());
    target.reference_corners = *options.reference_corners;
  } else {
    if (contents.reference_image.empty() || !contents.reference_corners) {
      throw InputError("replay: '" + bag + "' has no reference (" + options.topics.reference_image + " and " +
                       options.topics.reference_corners + "); give one with --reference IMAGE --corners ...");
    }
    target.reference_image = contents.reference_image;
    target.reference_corners = options.reference_corners.value_or(*contents.reference_corners);
  }
  const auto mount = [&](const std::string& frame, const char* sensor) {
    const auto found = contents.base_T_frame.find(frame);
    if (found == contents.base_T_frame.end()) {
      throw InputError("replay: '" + bag + "' has no /tf_static transform " + options.topics.base_frame + " → '" +
                       frame + "' (the " + sensor + "'s mount)");
    }
    return found->second;
  };
  target.robot_T_cam = mount(contents.image_frame, "camera");
  const Eigen::Isometry3d robot_T_laser = mount(contents.scan_frame, "laser");
  const Eigen::Vector3d laser_x_axis = robot_T_laser.linear().col(0);
  target.robot_T_laser = {robot_T_laser.translation().x(), robot_T_laser.translation().y(),
                          std::atan2(laser_x_axis.y(), laser_x_axis.x())};
  navigation::validate(target);
  return target;
}

void write_replay_json(const ReplaySummary& summary, const ReplayOptions& options, const std::string& failure_reason,
                       const std::filesystem::path& path) {
  nlohmann::json behaviors = nlohmann::json::array();
  for (const auto& [t, name] : summary.behaviors) {
    behaviors.push_back({{"t", t}, {"name", name}});
  }
  const nlohmann::json result = {
      {"bag", options.bag.string()},
      {"ticks", summary.ticks},
      {"duration_s", summary.duration_s},
      {"final_state", summary.final_state},
      {"failure_reason", failure_reason},
      {"recorded_commands", summary.recorded_commands},
      {"max_linear_difference_mps", summary.max_linear_difference},
      {"max_angular_difference_radps", summary.max_angular_difference},
      {"behaviors", behaviors},
  };
  std::ofstream file(path);
  file << result.dump(2) << "\n";
  if (!file) {
    throw InputError("--out: cannot write '" + path.string() + "'");
  }
}

}  // namespace

ReplaySummary replay_bag(const ReplayOptions& options) {
  if (!std::filesystem::is_regular_file(options.bag)) {
    throw InputError("replay: no bag file '" + options.bag.string() + "'");
  }
  const BagTopics& topics = options.topics;
  const BagContents contents = read_bag_contents(options.bag, topics);
  const navigation::MissionTarget target = replay_target(options, contents);
  navigation::Navigator navigator(options.config, target);

  std::error_code error;
  std::filesystem::create_directories(options.out_dir, error);
  if (error || !std::filesystem::is_directory(options.out_dir)) {
    throw InputError("--out: cannot create the folder '" + options.out_dir.string() + "' (" + error.message() + ")");
  }
  ReplaySummary summary;
  report::TrajectoryCsvWriter csv(options.out_dir / "trajectory.csv");
  std::ofstream commands(options.out_dir / "commands.csv");
  commands << "t,v,omega,recorded_v,recorded_omega\n";

  SensorCache cache(FreshnessLimits{});  // its staleness limits do not matter: a replay shows what the navigator did
  std::vector<report::MissionTick> ticks;
  std::optional<double> first_stamp;
  bool seen = false;
  // One tick per image, on the scans and odometry recorded up to its bag time: an image waits until a message of a
  // later time comes (or the bag ends), since rosbag orders messages of the same time arbitrarily.
  const auto tick_on = [&](const BagSensorMessage& message) {
    std::optional<navigation::SensorFrame> frame = cache.frame_for_image(message.image, message.image_stamp);
    if (!frame) {
      return true;  // not after the previous image
    }
    // The outputs' time starts at the first image, as vsnav run's does at the mission's start.
    first_stamp = first_stamp.value_or(message.image_stamp);
    frame->stamp -= *first_stamp;
    if (frame->scan) {
      frame->scan->stamp -= *first_stamp;
    }
    if (frame->odom) {
      frame->odom->stamp -= *first_stamp;
    }
    const navigation::TickReport tick = navigator.step(*frame);

    // The bag's odometry is the only pose a replay knows (the robot really went there, whatever the navigator says):
    // it stands for the true pose, without clearance; the navigator's own frame is the bag's odometry frame.
    sim::GroundTruth pose;
    pose.stamp = frame->stamp;
    pose.world_T_robot = tick.odom_T_robot;
    pose.clearance = std::numeric_limits<double>::quiet_NaN();
    const report::MissionTick row = experiments::mission_tick(tick, pose, geometry::Pose2{}, target.reference_corners, seen);
    ticks.push_back(row);
    seen = seen || row.target == report::TargetState::tracked;
    csv.write(row);
    if (summary.behaviors.empty() || summary.behaviors.back().second != row.behavior) {
      summary.behaviors.emplace_back(row.t, row.behavior);
    }

    commands << row.t << "," << tick.command.linear << "," << tick.command.angular;
    const auto recorded = contents.commands.find(message.bag_time);
    if (recorded != contents.commands.end()) {
      commands << "," << recorded->second.linear << "," << recorded->second.angular;
      ++summary.recorded_commands;
      summary.max_linear_difference =
          std::max(summary.max_linear_difference, std::abs(tick.command.linear - recorded->second.linear));
      summary.max_angular_difference =
          std::max(summary.max_angular_difference, std::abs(tick.command.angular - recorded->second.angular));
    } else {
      commands << ",,";
    }
    commands << "\n";
    ++summary.ticks;
    summary.duration_s = frame->stamp;
    return !navigator.finished();
  };
  std::optional<BagSensorMessage> pending_image;
  bool running = true;
  for_each_sensor_message(options.bag, topics, [&](const BagSensorMessage& message) {
    if (pending_image && message.bag_time > pending_image->bag_time) {
      running = tick_on(*pending_image);
      pending_image.reset();
      if (!running) {
        return false;
      }
    }
    switch (message.kind) {
      case BagSensorMessage::Kind::scan:
        cache.add_scan(message.scan);
        break;
      case BagSensorMessage::Kind::odometry:
        cache.add_odometry(message.odometry);
        break;
      case BagSensorMessage::Kind::image:
        if (pending_image) {
          running = tick_on(*pending_image);  // two images at one time: both tick, in the bag's order
        }
        pending_image = message;
        break;
    }
    return running;
  });
  if (pending_image && running) {
    tick_on(*pending_image);
  }
  if (ticks.empty()) {
    throw InputError("replay: '" + options.bag.string() + "' has no image on " + topics.image);
  }
  commands.close();
  summary.final_state = std::string(navigation::to_string(navigator.state()));
  report::save_mission_timeseries(ticks, options.out_dir / "timeseries.png");
  write_replay_json(summary, options, navigator.failure_reason(), options.out_dir / "replay.json");
  summary.files = {options.out_dir / "trajectory.csv", options.out_dir / "commands.csv",
                   options.out_dir / "timeseries.png", options.out_dir / "replay.json"};
  return summary;
}

}  // namespace vsnav::ros_adapter
