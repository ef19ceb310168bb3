#include "vsnav/experiments/mission_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <system_error>

#include "vsnav/error.hpp"
#include "vsnav/report/mission_plot.hpp"
#include "vsnav/report/mission_report.hpp"
#include "vsnav/sim/ground_truth.hpp"
#include "vsnav/sim/shortest_path.hpp"

namespace vsnav::experiments {

namespace {

constexpr int kSamplesPerSegment = 12;

// The curve of de Boor points B₀ … B_n (THESIS §4 step 7): S₀ = B₀, S_n = B_n, S_i = (B_{i−1} + 4B_i + B_{i+1})/6,
// and segment i is the Bézier curve S_i, (2B_i + B_{i+1})/3, (B_i + 2B_{i+1})/3, S_{i+1}.
std::vector<Eigen::Vector2d> sample_de_boor_curve(const std::vector<Eigen::Vector2d>& b) {
  std::vector<Eigen::Vector2d> samples;
  const std::size_t n = b.size();
  if (n < 2) {
    return samples;
  }
  const auto s = [&](std::size_t i) -> Eigen::Vector2d {
    return i == 0 || i == n - 1 ? b[i] : Eigen::Vector2d((b[i - 1] + 4.0 * b[i] + b[i + 1]) / 6.0);
  };
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Eigen::Vector2d p0 = s(i);
    const Eigen::Vector2d p1 = (2.0 * b[i] + b[i + 1]) / 3.0;
    const Eigen::Vector2d p2 = (b[i] + 2.0 * b[i + 1]) / 3.0;
    const Eigen::Vector2d p3 = s(i + 1);
    for (int k = i == 0 ? 0 : 1; k <= kSamplesPerSegment; ++k) {
      const double u = static_cast<double>(k) / kSamplesPerSegment;
      const double w = 1.0 - u;
      samples.push_back(w * w * w * p0 + 3.0 * w * w * u * p1 + 3.0 * w * u * u * p2 + u * u * u * p3);
    }
  }
  return samples;
}

report::TargetState target_state(navigation::TargetState state, bool seen_before) {
  switch (state) {
    case navigation::TargetState::visible:
      return report::TargetState::tracked;
    case navigation::TargetState::estimated:
      return report::TargetState::estimated;
    case navigation::TargetState::absent:
      break;
  }
  return seen_before ? report::TargetState::lost : report::TargetState::unseen;
}

double rms_distance(const vision::Quad& a, const vision::Quad& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sum += (a[i] - b[i]).squaredNorm();
  }
  return std::sqrt(sum / static_cast<double>(a.size()));
}

// [m] the height of the standing body a tracked obstacle is boxed as in the camera video.
constexpr double kTrackBoxHeight = 1.7;

// The tick's tracked obstacles as the camera sees them: each the box of a standing body of its radius, in front of
// the camera (the drawing clips what falls outside the image).
std::vector<report::TrackBox> tracks_in_view(const navigation::TickReport& tick, const sim::CameraConfig& camera) {
  std::vector<report::TrackBox> boxes;
  const sim::LevelCameraPose pose = sim::camera_pose_on_robot(geometry::Pose2{}, camera.mount);  // robot frame
  const Eigen::Isometry3d optical_T_robot = pose.world_T_optical().inverse();
  const geometry::PinholeCamera pinhole = camera.pinhole();
  for (const navigation::TrackedObstacle& track : tick.tracks) {
    const Eigen::Vector2d away = track.position - pose.world_T_camera.translation();
    if (away.norm() <= track.radius) {
      continue;
    }
    const Eigen::Vector2d side = track.radius * Eigen::Vector2d(-away.y(), away.x()).normalized();
    const Eigen::Vector2d near = track.position - track.radius * away.normalized();
    const auto pixel = [&](const Eigen::Vector2d& floor, double height) {
      return pinhole.project(optical_T_robot * Eigen::Vector3d(floor.x(), floor.y(), height));
    };
    const auto top_left = pixel(near + side, kTrackBoxHeight);
    const auto bottom_right = pixel(near - side, 0.0);
    if (top_left && bottom_right) {
      boxes.push_back({track.id, track.moving, *top_left, *bottom_right});
    }
  }
  return boxes;
}

// The landmark's corners in the reference image (the view at the goal), as the navigator's target has them.
vision::Quad reference_corners(const sim::Scenario& scenario) {
  const sim::Poster* poster = scenario.world.find_poster(scenario.mission.landmark);
  vision::Quad corners{};
  if (poster == nullptr) {
    return corners;
  }
  const auto projected = sim::poster_corners_in_image(
      *poster, sim::camera_pose_on_robot(scenario.mission.goal, scenario.sensors.camera.mount),
      scenario.sensors.camera.pinhole());
  for (std::size_t i = 0; i < corners.size(); ++i) {
    corners[i] = projected[i].value_or(Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN()));
  }
  return corners;
}

}  // namespace

report::MissionTick mission_tick(const navigation::TickReport& tick, const sim::GroundTruth& truth,
                                 const geometry::Pose2& world_T_start, const vision::Quad& reference_px,
                                 bool seen_before) {
  report::MissionTick out;
  out.t = tick.stamp;
  out.world_T_robot = truth.world_T_robot;
  out.world_T_robot_estimated = world_T_start * tick.odom_T_robot;
  out.v = tick.command.linear;
  out.omega = tick.command.angular;
  out.behavior = std::string(navigation::to_string(tick.behavior));
  out.lambda = tick.lambda;
  out.target = target_state(tick.target, seen_before);
  const std::optional<vision::Quad>& corners =
      tick.target == navigation::TargetState::visible ? tick.visible_corners : tick.virtual_corners;
  if (tick.target != navigation::TargetState::absent && corners) {
    out.visual_error_px = rms_distance(*corners, reference_px);
  }
  out.clearance = truth.clearance;
  out.leading_edge_unseen = tick.leading_edge_unseen;
  out.leg = tick.leg;
  out.yielding = tick.yielding;
  return out;
}

std::optional<double> people_clearance(const sim::Scenario& scenario, const sim::GroundTruth& truth) {
  if (truth.walkers.empty()) {
    return std::nullopt;
  }
  double clearance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < truth.walkers.size(); ++i) {
    clearance = std::min(clearance, (truth.walkers[i].position - truth.world_T_robot.translation()).norm() -
                                        scenario.world.people[i].radius - scenario.robot.radius);
  }
  return clearance;
}

report::MissionSnapshot mission_snapshot(const navigation::TickReport& tick, const sim::GroundTruth& truth) {
  report::MissionSnapshot snapshot;
  snapshot.t = tick.stamp;
  snapshot.behavior = std::string(navigation::to_string(tick.behavior));
  snapshot.world_T_robot = truth.world_T_robot;
  // The obstacle it goes round, else the one it predicts a collision with: the boundaries of everything else
  // the laser sees (walls included) would hide the map.
  std::optional<std::size_t> obstacle = tick.avoided_obstacle;
  if (!obstacle && tick.predicted_collision) {
    obstacle = tick.predicted_collision->obstacle;
  }
  if (obstacle && *obstacle < tick.obstacle_boundaries.size()) {
    std::vector<Eigen::Vector2d> curve = sample_de_boor_curve(tick.obstacle_boundaries[*obstacle]);
    for (Eigen::Vector2d& point : curve) {
      point = truth.world_T_robot * point;  // the boundary is in the robot frame of the tick
    }
    if (!curve.empty()) {
      snapshot.boundaries.push_back(std::move(curve));
    }
  }
  // The goal it servos on while the target is out of sight: where its virtual target puts it.
  if (tick.target == navigation::TargetState::estimated && tick.goal_T_robot) {
    snapshot.world_T_goal_estimated = truth.world_T_robot * tick.goal_T_robot->inverse();
  }
  return snapshot;
}

MissionRecorder::MissionRecorder(const sim::Scenario& scenario, const MissionOutputOptions& options)
    : scenario_(scenario), options_(options), reference_px_(reference_corners(scenario)) {
  if (options_.out_dir.empty()) {
    if (options_.video) {
      throw InputError("the camera video needs an output folder");
    }
    return;
  }
  std::error_code error;
  std::filesystem::create_directories(options_.out_dir, error);
  if (error || !std::filesystem::is_directory(options_.out_dir)) {
    throw InputError("--out: cannot create the folder '" + options_.out_dir.string() + "' (" + error.message() + ")");
  }
  csv_.emplace(options_.out_dir / "trajectory.csv");
  files_.push_back(csv_->path());
  if (options_.video) {
    const sim::CameraConfig& camera = scenario.sensors.camera;
    video_.emplace(options_.out_dir / "camera.mp4", cv::Size(camera.width, camera.height), camera.rate_hz);
    files_.push_back(options_.out_dir / "camera.mp4");
  }
}

void MissionRecorder::name_run(std::uint64_t seed, const std::string& method) {
  seed_ = seed;
  method_ = method;
}

// The tick's moving tracks, put in the world frame with the true pose, each appended to its path.
void MissionRecorder::record_moving_tracks(const navigation::TickReport& tick, const sim::GroundTruth& truth) {
  for (const navigation::TrackedObstacle& track : tick.tracks) {
    if (!track.moving) {
      continue;
    }
    auto path = std::find_if(track_paths_.begin(), track_paths_.end(),
                             [&](const report::TrackPath& p) { return p.id == track.id; });
    if (path == track_paths_.end()) {
      path = track_paths_.insert(track_paths_.end(), report::TrackPath{track.id, {}, Eigen::Vector2d::Zero()});
    }
    path->points.push_back(truth.world_T_robot * track.position);
    path->last_velocity = truth.world_T_robot.rotation() * track.velocity;
  }
}

void MissionRecorder::observe(const navigation::TickReport& tick, const sim::GroundTruth& truth,
                              const navigation::SensorFrame& frame) {
  ticks_.push_back(mission_tick(tick, truth, scenario_.robot.start, reference_px_, seen_));
  ticks_.back().people_clearance = people_clearance(scenario_, truth);
  record_moving_tracks(tick, truth);
  if (truth.contact) {
    contact_approach_speed_ = truth.contact->approach_speed;
  }
  const report::MissionTick& recorded = ticks_.back();
  seen_ = seen_ || recorded.target == report::TargetState::tracked;
  if (ticks_.size() == 1 || recorded.behavior != ticks_[ticks_.size() - 2].behavior) {
    snapshots_.push_back(mission_snapshot(tick, truth));
  }
  person_stay_.resize(truth.people.size());
  for (std::size_t i = 0; i < truth.people.size(); ++i) {
    if (!truth.people[i]) {
      person_stay_[i].reset();  // gone: a later stay is a new entry
    } else if (person_stay_[i]) {
      people_[*person_stay_[i]].to_s = recorded.t;
    } else {
      const double radius = i < scenario_.faults.person.size() ? scenario_.faults.person[i].radius : 0.0;
      // The simulator places a person at the start of a step: the tick before this one.
      const double since = ticks_.size() >= 2 ? ticks_[ticks_.size() - 2].t : recorded.t;
      person_stay_[i] = people_.size();
      people_.push_back({*truth.people[i], radius, since, recorded.t});
    }
  }
  if (csv_) {
    csv_->write(recorded);
    if (last_checkpoint_ < 0.0 || recorded.t - last_checkpoint_ >= kCheckpointPeriod) {
      // Should the process end now (killed, crashed), the folder says how far the run got and that it did not end.
      report::MissionVerdict unfinished;
      unfinished.interrupted = true;
      unfinished.failure_reason = "interrupted: the run had reached t = " + std::to_string(recorded.t) +
                                  " s when this was written and did not end (killed, or still running)";
      report::write_mission_metrics(metrics_so_far(unfinished, seed_, method_),
                                    options_.out_dir / "metrics.json");
      last_checkpoint_ = recorded.t;
    }
  }
  if (video_) {
    // The image the navigator saw, noise, blur and exposure included; a tick without one shows the last
    // image again, so that the video keeps the mission's time.
    if (frame.image) {
      last_image_ = frame.image->clone();  // the simulator reuses the frame's memory for its next image
    }
    if (!last_image_.empty()) {
      report::CameraFrame camera_frame;
      camera_frame.t = recorded.t;
      camera_frame.image = last_image_;
      camera_frame.tracked_corners = tick.visible_corners;
      camera_frame.virtual_corners = tick.virtual_corners;
      camera_frame.behavior = recorded.behavior;
      camera_frame.target = recorded.target;
      camera_frame.tracks = tracks_in_view(tick, scenario_.sensors.camera);
      video_->write(camera_frame);
    }
  }
}

report::MissionMetrics MissionRecorder::metrics_so_far(const report::MissionVerdict& verdict, std::uint64_t seed,
                                                       const std::string& method) const {
  report::MissionMetrics metrics = report::compute_mission_metrics(ticks_, scenario_.mission.goal, verdict);
  if (!scenario_.mission.route.empty()) {
    std::vector<geometry::Pose2> world_T_keys;
    for (const sim::RouteKeyView& key : scenario_.mission.route) {
      world_T_keys.push_back(key.goal);
    }
    metrics.route = report::compute_route_metrics(ticks_, world_T_keys, verdict.success);
  }
  metrics.seed = seed;
  metrics.method = method;
  metrics.scenario = scenario_.name;
  return metrics;
}

std::optional<report::MissionMetrics> MissionRecorder::abandon(const std::string& reason) {
  if (ticks_.empty()) {
    return std::nullopt;
  }
  report::MissionVerdict verdict;
  verdict.interrupted = true;
  verdict.failure_reason = "interrupted: " + reason;
  const report::MissionMetrics metrics = metrics_so_far(verdict, seed_, method_);
  if (!options_.out_dir.empty()) {
    report::write_mission_metrics(metrics, options_.out_dir / "metrics.json");
  }
  return metrics;
}

namespace {

// The yardstick of the path length: the shortest collision-free path from the start to the goal, through every
// key view of a route in its order.
std::optional<sim::FreePath> shortest_mission_path(const sim::Scenario& scenario) {
  std::vector<Eigen::Vector2d> points{scenario.robot.start.translation()};
  for (const sim::RouteKeyView& key : scenario.mission.route) {
    points.push_back(key.goal.translation());
  }
  if (scenario.mission.route.empty()) {
    points.push_back(scenario.mission.goal.translation());
  }
  return sim::shortest_free_path_through(scenario.world, points, scenario.robot.radius);
}

}  // namespace

report::MissionMetrics MissionRecorder::finish(const MissionOutcome& outcome, std::uint64_t seed,
                                               const std::string& method) {
  if (ticks_.empty()) {
    throw Error("MissionRecorder::finish: the mission made no tick");
  }
  report::MissionVerdict verdict;
  verdict.success = outcome.result == MissionResult::success;
  verdict.collided = outcome.result == MissionResult::collided;
  verdict.interrupted = outcome.result == MissionResult::interrupted;
  verdict.failure_reason = verdict.success ? "" : std::string(to_string(outcome.result)) + ": " + outcome.reason;
  verdict.stops_for_recognition = outcome.stops_for_recognition;
  verdict.stereo_fallbacks = outcome.stereo_fallbacks;
  verdict.contact_approach_speed = contact_approach_speed_;
  report::MissionMetrics metrics = metrics_so_far(verdict, seed, method);
  metrics.real_time_factor = outcome.real_time_factor();
  if (const auto shortest = shortest_mission_path(scenario_)) {
    metrics.shortest_path_m = shortest->length;
    if (shortest->length > 0.0) {
      metrics.path_length_ratio = metrics.path_length_m / shortest->length;
    }
  }
  for (const std::optional<std::size_t>& stay : person_stay_) {
    if (stay) {
      people_[*stay].to_s.reset();  // still there when the run ended
    }
  }
  if (options_.out_dir.empty()) {
    return metrics;
  }
  csv_.reset();    // closes trajectory.csv
  video_.reset();  // finishes camera.mp4
  const std::filesystem::path& dir = options_.out_dir;
  report::write_mission_metrics(metrics, dir / "metrics.json");
  report::save_mission_map(scenario_, ticks_, snapshots_, dir / "map.png", people_, track_paths_);
  report::save_mission_map(scenario_, ticks_, snapshots_, dir / "map.svg", people_, track_paths_);
  report::save_mission_timeseries(ticks_, dir / "timeseries.png");
  report::MissionReportFiles links;
  if (options_.video) {
    links.video = "camera.mp4";
  }
  report::write_mission_report(metrics, links, dir / "report.html");
  for (const char* name : {"metrics.json", "map.png", "map.svg", "timeseries.png", "report.html"}) {
    files_.push_back(dir / name);
  }
  return metrics;
}

}  // namespace vsnav::experiments
