#include "vsnav_ros/navigator_session.hpp"

#include "vsnav/error.hpp"
#include "vsnav/geometry/se3.hpp"
#include "vsnav/navigation/navigator.hpp"
#include "vsnav/navigation/navigator_config.hpp"
#include "vsnav/navigation/route_folder.hpp"
#include "vsnav/vision/image_io.hpp"
#include "vsnav_ros/sensor_cache.hpp"
#include "vsnav_ros/status_json.hpp"

namespace vsnav::ros_adapter {

namespace {

enum class MissionStatus { idle, running, reached, failed };

const char* name(MissionStatus status) {
  switch (status) {
    case MissionStatus::idle:
      return "idle";
    case MissionStatus::running:
      return "running";
    case MissionStatus::reached:
      return "reached";
    case MissionStatus::failed:
      return "failed";
  }
  return "unknown";
}

// The target's mounts, and the first key view's reference: a route's navigator takes each leg's from the route.
navigation::MissionTarget route_target_of(const NodeParameters& p, const navigation::Route& route) {
  if (!p.reference_image.empty() || !p.reference_corners.empty()) {
    throw ConfigError("~route", "give ~route (a taught route) or ~reference_image with ~reference_corners, not both");
  }
  navigation::MissionTarget target;
  const navigation::KeyView& first = route.key_views.front();
  target.reference_image = first.reference_image;
  target.reference_corners = first.reference_corners;
  target.poster_size = first.landmark_size;
  target.robot_T_cam = geometry::robot_T_cam(p.camera_x, p.camera_y, p.camera_z, p.camera_tilt);
  target.robot_T_laser = {p.laser_x, p.laser_y, p.laser_yaw};
  return target;
}

std::optional<navigation::Route> route_of(const NodeParameters& p) {
  if (p.route.empty()) {
    return std::nullopt;
  }
  return navigation::load_route(p.route);
}

navigation::MissionTarget target_of(const NodeParameters& p, const std::optional<navigation::Route>& route) {
  if (route) {
    return route_target_of(p, *route);
  }
  navigation::MissionTarget target;
  if (p.reference_image.empty()) {
    throw ConfigError("~reference_image",
                      "is required: the camera's view from the goal pose (an image file), or give ~route");
  }
  target.reference_image = vision::load_grey_image(p.reference_image);
  if (p.reference_corners.size() != 8) {
    throw ConfigError("~reference_corners",
                      "needs 8 numbers x1,y1,...,x4,y4 [px] (top-left, top-right, bottom-right, bottom-left corner of "
                      "the poster in the reference image); got " + std::to_string(p.reference_corners.size()));
  }
  for (std::size_t i = 0; i < 4; ++i) {
    target.reference_corners[i] = Eigen::Vector2d(p.reference_corners[2 * i], p.reference_corners[2 * i + 1]);
  }
  if (!p.poster_size.empty()) {
    if (p.poster_size.size() != 2) {
      throw ConfigError("~poster_size", "needs 2 numbers: width, height [m]");
    }
    target.poster_size = Eigen::Vector2d(p.poster_size[0], p.poster_size[1]);
  }
  target.robot_T_cam = geometry::robot_T_cam(p.camera_x, p.camera_y, p.camera_z, p.camera_tilt);
  target.robot_T_laser = {p.laser_x, p.laser_y, p.laser_yaw};
  return target;
}

navigation::NavigatorConfig config_of(const NodeParameters& p) {
  const navigation::NavigatorConfig base =
      p.config_file.empty() ? navigation::NavigatorConfig{} : navigation::load_navigator_config(p.config_file);
  return navigation::apply_overrides(base, p.assignments);
}

}  // namespace

struct NavigatorSession::Impl {
  navigation::NavigatorConfig config;
  std::optional<navigation::Route> route;
  navigation::MissionTarget target;
  SensorCache cache;
  DrawingSettings drawing;
  bool autostart;
  std::optional<geometry::PinholeCamera> camera;
  std::unique_ptr<navigation::Navigator> navigator;
  MissionStatus status;
  std::vector<geometry::Pose2> odom_T_keys;  // the route's key views, from the mission's first tick on

  Impl(const NodeParameters& p, navigation::NavigatorConfig c)
      : config(std::move(c)),
        route(route_of(p)),
        target(target_of(p, route)),
        cache(FreshnessLimits{config.safety.laser_timeout, p.odom_timeout, p.image_timeout}),
        drawing(drawing_settings(config)),
        autostart(p.autostart),
        status(p.autostart ? MissionStatus::running : MissionStatus::idle) {}

  SessionOutput stopped(double stamp, const std::string& note) const {
    SessionOutput output;
    output.status = idle_status_json(stamp, name(status), note);
    return output;
  }
};

NavigatorSession::NavigatorSession(const NodeParameters& parameters)
    : impl_(std::make_unique<Impl>(parameters, config_of(parameters))) {}

NavigatorSession::~NavigatorSession() = default;

void NavigatorSession::on_camera(const geometry::PinholeCamera& camera) { impl_->camera = camera; }
void NavigatorSession::on_scan(laser::LaserScan scan) { impl_->cache.add_scan(std::move(scan)); }
void NavigatorSession::on_odometry(const navigation::OdometryReading& reading) { impl_->cache.add_odometry(reading); }

std::optional<SessionOutput> NavigatorSession::on_image(const cv::Mat& grey, double stamp, double now) {
  Impl& s = *impl_;
  s.cache.image_received(now);
  if (s.status != MissionStatus::running) {
    return std::nullopt;
  }
  if (!s.navigator) {
    if (!s.camera) {
      return s.stopped(stamp, "no camera_info received yet");
    }
    s.target.camera = *s.camera;
    try {
      s.navigator = s.route ? std::make_unique<navigation::Navigator>(s.config, s.target, *s.route)
                            : std::make_unique<navigation::Navigator>(s.config, s.target);
      s.odom_T_keys.clear();
    } catch (const Error& e) {
      // The reference does not fit this camera (another size, corners outside it): nothing can run.
      s.status = MissionStatus::failed;
      return s.stopped(stamp, e.what());
    }
  }
  const std::optional<navigation::SensorFrame> frame = s.cache.frame_for_image(grey, stamp);
  if (!frame) {
    return s.stopped(stamp, "image stamp not after the previous one (time jumped back?): call ~reset");
  }
  SessionOutput output;
  try {
    output.tick = s.navigator->step(*frame);
  } catch (const InputError& e) {
    return s.stopped(stamp, e.what());  // a scan or image the navigator cannot read: stand still, say why
  }
  navigation::TickReport& tick = *output.tick;
  const std::string stale = s.cache.stale_data(stamp);
  if (!stale.empty()) {
    tick.command = {};  // the navigator's command rests on data that is too old
  }
  if (s.navigator->finished()) {
    s.status = s.navigator->state() == navigation::MissionState::reached ? MissionStatus::reached : MissionStatus::failed;
  }
  output.command = tick.command;
  // Why the command is zero: data too old here, else the navigator's laser check (stale or frozen), else its reason.
  std::string note = stale;
  if (note.empty()) {
    note = tick.laser_stale ? std::string(navigation::laser_stop_reason(tick)) : s.navigator->failure_reason();
  }
  output.status = tick_status_json(tick, name(s.status), note);
  output.drawing = tick_drawing(tick, s.drawing);
  if (s.route) {
    if (s.odom_T_keys.empty()) {
      // The route was taught from where its first relative pose begins: where this mission began.
      for (const geometry::Pose2& start_T_key : navigation::key_view_poses(*s.route)) {
        s.odom_T_keys.push_back(tick.odom_T_robot * start_T_key);
      }
    }
    draw_key_views(output.drawing, s.odom_T_keys, tick);
  }
  return output;
}

std::optional<SessionOutput> NavigatorSession::on_watchdog(double now) {
  Impl& s = *impl_;
  if (s.status != MissionStatus::running) {
    return std::nullopt;
  }
  const std::string missing = s.cache.missing_images(now);
  if (missing.empty()) {
    return std::nullopt;
  }
  return s.stopped(now, missing);
}

ServiceOutcome NavigatorSession::start() {
  Impl& s = *impl_;
  ServiceOutcome outcome;
  outcome.success = s.status == MissionStatus::idle || s.status == MissionStatus::running;
  if (outcome.success) {
    s.status = MissionStatus::running;
    outcome.message = "mission running";
  } else {
    outcome.message = std::string("the mission is ") + name(s.status) + ": call ~reset to start a new one";
  }
  outcome.output = s.stopped(s.cache.last_image_stamp().value_or(0.0), outcome.message);
  return outcome;
}

ServiceOutcome NavigatorSession::cancel() {
  Impl& s = *impl_;
  s.status = MissionStatus::idle;
  ServiceOutcome outcome;
  outcome.success = true;
  outcome.message = "mission cancelled; ~start resumes it, ~reset begins a new one";
  outcome.output = s.stopped(s.cache.last_image_stamp().value_or(0.0), "cancelled");
  return outcome;
}

ServiceOutcome NavigatorSession::reset() {
  Impl& s = *impl_;
  s.navigator.reset();
  s.cache.reset();
  s.status = s.autostart ? MissionStatus::running : MissionStatus::idle;
  ServiceOutcome outcome;
  outcome.success = true;
  outcome.message = std::string("new mission, ") + name(s.status);
  outcome.output = s.stopped(0.0, "reset");
  return outcome;
}

std::string NavigatorSession::state() const { return name(impl_->status); }

}  // namespace vsnav::ros_adapter
