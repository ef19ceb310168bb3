// replay_bag (bag_files.hpp): a recorded bag through the navigator, open loop, on the reader of bag_io.hpp.

#include <cmath>
#include <fstream>
#include <limits>
#include <memory>

#include "vsnav/error.hpp"
#include "vsnav/experiments/mission_recorder.hpp"
#include "vsnav/navigation/navigator.hpp"
#include "vsnav/report/mission_plot.hpp"
#include "vsnav/report/replay_report.hpp"
#include "vsnav/report/trajectory_csv.hpp"
#include "vsnav/sim/ground_truth.hpp"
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
  // The mounts from the bag's /tf_static, through chains of frames (base_link → camera_link → camera_optical).
  const auto mount = [&](const std::string& frame, const char* sensor) {
    const std::optional<Eigen::Isometry3d> base_T_frame =
        contents.static_transforms.lookup(options.topics.base_frame, frame);
    if (!base_T_frame) {
      throw InputError("replay: '" + bag + "' has no /tf_static transforms from " + options.topics.base_frame +
                       " to '" + frame + "' (the " + sensor + "'s mount); its tf_static goes " +
                       (contents.static_transforms.empty() ? std::string("nowhere (none in the bag)")
                                                           : contents.static_transforms.chain(frame)));
    }
    return *base_T_frame;
  };
  target.robot_T_cam = mount(contents.image_frame, "camera");
  const Eigen::Isometry3d robot_T_laser = mount(contents.scan_frame, "laser");
  const Eigen::Vector3d laser_x_axis = robot_T_laser.linear().col(0);
  target.robot_T_laser = {robot_T_laser.translation().x(), robot_T_laser.translation().y(),
                          std::atan2(laser_x_axis.y(), laser_x_axis.x())};
  navigation::validate(target);
  return target;
}

}  // namespace

ReplaySummary replay_bag(const ReplayOptions& options) {
  if (!std::filesystem::is_regular_file(options.bag)) {
    throw InputError("replay: no bag file '" + options.bag.string() + "'");
  }
  const BagTopics& topics = options.topics;
  const BagContents contents = read_bag_contents(options.bag, topics);
  const navigation::MissionTarget target = replay_target(options, contents);
  // A route recorded in the bag is repeated as recorded, unless --reference gives one goal instead.
  const bool repeat_route = contents.route && !options.reference_image;
  const std::unique_ptr<navigation::Navigator> navigator =
      repeat_route ? std::make_unique<navigation::Navigator>(options.config, target, *contents.route)
                   : std::make_unique<navigation::Navigator>(options.config, target);
  const sim::Scenario* scenario = options.scenario ? &*options.scenario : nullptr;

  std::error_code error;
  std::filesystem::create_directories(options.out_dir, error);
  if (error || !std::filesystem::is_directory(options.out_dir)) {
    throw InputError("--out: cannot create the folder '" + options.out_dir.string() + "' (" + error.message() + ")");
  }
  report::ReplayFacts facts;
  facts.bag = options.bag.string();
  report::TrajectoryCsvWriter csv(options.out_dir / "trajectory.csv");
  std::ofstream commands(options.out_dir / "commands.csv");
  commands << "t,v,omega,recorded_v,recorded_omega\n";

  SensorCache cache(FreshnessLimits{});  // its staleness limits do not matter: a replay shows what the navigator did
  std::vector<report::MissionTick> ticks;
  std::vector<report::MissionSnapshot> snapshots;
  std::optional<double> first_stamp;
  std::optional<navigation::OdometryReading> true_pose;  // the latest ground truth, map → base_link
  // Where the odometry frame lies in the world: fixed at the first tick, from the ground truth when there is one
  // (the odometry started where the robot truly was), else at the scenario's start, else the world's origin.
  std::optional<geometry::Pose2> world_T_odom;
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
    const navigation::TickReport tick = navigator->step(*frame);
    if (!world_T_odom) {
      world_T_odom = true_pose ? true_pose->odom_T_robot * tick.odom_T_robot.inverse()
                               : scenario ? scenario->robot.start : geometry::Pose2{};
    }

    // The true pose where the bag has one; else the odometry's, the only pose a robot knows (it really went there,
    // whatever the navigator says). The clearance only from a true pose in the scenario's world.
    sim::GroundTruth pose;
    pose.stamp = frame->stamp;
    pose.world_T_robot = true_pose ? true_pose->odom_T_robot : *world_T_odom * tick.odom_T_robot;
    pose.clearance = true_pose && scenario ? sim::robot_clearance(scenario->world, pose.world_T_robot.translation(),
                                                                  scenario->robot.radius)
                                           : std::numeric_limits<double>::quiet_NaN();
    const report::MissionTick row = experiments::mission_tick(tick, pose, *world_T_odom, target.reference_corners, seen);
    ticks.push_back(row);
    seen = seen || row.target == report::TargetState::tracked;
    csv.write(row);
    if (ticks.size() == 1 || row.behavior != ticks[ticks.size() - 2].behavior) {
      snapshots.push_back(experiments::mission_snapshot(tick, pose));
    }

    commands << row.t << "," << tick.command.linear << "," << tick.command.angular;
    const auto recorded = contents.commands.find(message.bag_time);
    if (recorded != contents.commands.end()) {
      commands << "," << recorded->second.linear << "," << recorded->second.angular;
      ++facts.recorded_commands;
      facts.max_linear_difference_mps =
          std::max(facts.max_linear_difference_mps, std::abs(tick.command.linear - recorded->second.linear));
      facts.max_angular_difference_radps =
          std::max(facts.max_angular_difference_radps, std::abs(tick.command.angular - recorded->second.angular));
    } else {
      commands << ",,";
    }
    commands << "\n";
    return !navigator->finished();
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
      case BagSensorMessage::Kind::ground_truth:
        true_pose = message.odometry;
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
  if (!commands) {
    throw InputError("--out: cannot write '" + (options.out_dir / "commands.csv").string() + "'");
  }

  facts.final_state = std::string(navigation::to_string(navigator->state()));
  facts.failure_reason = navigator->failure_reason();
  facts.stops_for_recognition = navigator->behavior_machine().stops_for_recognition();
  facts.ground_truth = true_pose.has_value();
  facts.world_T_goal = scenario ? std::optional<geometry::Pose2>(scenario->mission.goal) : contents.map_T_goal;
  if (scenario) {
    facts.scenario = scenario->name;
    facts.goal_tolerance_m = scenario->mission.goal_tolerance_m;
    facts.clearance_known = facts.ground_truth;
  }
  ReplaySummary summary;
  summary.metrics = report::compute_replay_metrics(ticks, facts);
  const std::filesystem::path& dir = options.out_dir;
  summary.files = {dir / "trajectory.csv", dir / "commands.csv", dir / "metrics.json", dir / "timeseries.png"};
  report::write_replay_metrics(summary.metrics, dir / "metrics.json");
  report::save_mission_timeseries(ticks, dir / "timeseries.png");
  report::ReplayReportFiles links;
  if (scenario) {
    report::save_mission_map(*scenario, ticks, snapshots, dir / "map.png");
    report::save_mission_map(*scenario, ticks, snapshots, dir / "map.svg");
    summary.files.push_back(dir / "map.png");
    summary.files.push_back(dir / "map.svg");
    links.map = "map.svg";
  }
  report::write_replay_report(summary.metrics, links, dir / "report.html");
  summary.files.push_back(dir / "report.html");
  return summary;
}

}  // namespace vsnav::ros_adapter
