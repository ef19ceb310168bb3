#include "vsnav/navigation/navigator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "vsnav/control/goal_reaching.hpp"
#include "vsnav/control/heading_controller.hpp"
#include "vsnav/control/path_following.hpp"
#include "vsnav/control/potential_field.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/path_error.hpp"
#include "vsnav/geometry/se3.hpp"
#include "vsnav/laser/frozen_scan_detector.hpp"
#include "vsnav/laser/obstacle_boundary.hpp"

namespace vsnav::navigation {

namespace {

// The laws that run as a SphericalGoalTask: every law on spherical features, and the switching scheme (on
// perspective points lifted to the sphere, for the perspective model).
bool uses_spherical_task(const ServoParams& servo) {
  return servo.features == FeatureModel::spherical || servo.law == kSwitchingLawName;
}

// The behaviours after which the switching scheme plans afresh: an avoidance moved the robot off its path.
bool after_detour(Behavior behavior) {
  return behavior == Behavior::avoid || behavior == Behavior::estimate || behavior == Behavior::reacquire;
}

// Where the poster's centre must be for the detector to be worth running while the target is lost: in
// front of the camera and inside the image.
bool centre_in_view(const TargetEstimate& estimate, const geometry::PinholeCamera& camera) {
  return camera.is_visible(estimate.cam_centre);
}

// [1] the final approach starts this many stop distances from the goal.
constexpr double kDockingRadius = 3.0;

// [m] an avoidance that has not moved the robot this far within avoidance.blocked_timeout is blocked.
constexpr double kProgressDistance = 0.15;

// The final approach to the goal: υ = γ x_g, ω = −k θ, with x_g the goal's offset along the robot's heading,
// θ the heading error; the goal is reached when both are within the law's stop tolerances.
control::ServoOutput docking_command(const geometry::Pose2& goal_T_robot, const control::ServoLawParams& params) {
  const control::GoalReachingGains& gains = params.goal;
  const double heading = geometry::wrap_angle(goal_T_robot.theta);
  const double ahead = goal_T_robot.inverse().x;  // > 0: the goal is in front of the robot
  control::ServoOutput output;
  output.error_norm = std::hypot(goal_T_robot.x, goal_T_robot.y);
  output.at_goal = std::abs(ahead) < gains.stop_distance && std::abs(heading) < gains.stop_heading;
  if (!output.at_goal) {
    output.command.linear = std::clamp(gains.distance_gain * ahead, -params.max_linear_velocity, params.max_linear_velocity);
    output.command.angular =
        std::clamp(-gains.bearing_gain * heading, -params.max_angular_velocity, params.max_angular_velocity);
  }
  return output;
}

// The observation of an image the tracker was not run on: the target is not in it, as far as anyone knows.
vision::LandmarkObservation not_looked_for() {
  vision::LandmarkObservation observation;
  observation.status = vision::LandmarkStatus::lost;
  observation.corners.fill(Eigen::Vector2d::Zero());
  return observation;
}

}  // namespace

std::string_view to_string(MissionState state) {
  switch (state) {
    case MissionState::running:
      return "running";
    case MissionState::reached:
      return "reached";
    case MissionState::failed:
      return "failed";
  }
  return "unknown";
}

struct Navigator::Impl {
  Impl(const NavigatorConfig& config, const MissionTarget& target)
      : Impl(config, target,
             vision::LandmarkTracker(target.reference_image, target.reference_corners, config.tracker,
                                     vision::PlanarCamera{target.camera.K(), 0.0})) {}

  // Everything of a new mission around a tracker built before (restart: its reference model is kept).
  Impl(const NavigatorConfig& config, const MissionTarget& target, vision::LandmarkTracker&& landmark_tracker)
      : motion(make_motion_estimator(config.motion, config.stereo, target)),
        tracker(std::move(landmark_tracker)),
        obstacles(config.laser, target.robot_T_laser),
        law(uses_spherical_task(config.servo)
                ? nullptr
                : control::make_servo_law(config.servo.law, config.servo.law_params, target.robot_T_cam)),
        footprint(laser::Footprint::disk(config.robot.radius)),
        guarded_footprint(laser::Footprint::disk(config.robot.radius + config.safety.prediction_margin)),
        frozen_scans(config.safety.frozen_scans) {
    for (std::size_t i = 0; i < 4; ++i) {
      const Eigen::Vector3d ray = target.camera.K_inverse() * target.reference_corners[i].homogeneous();
      desired_points.push_back(ray.head<2>());
    }
    if (uses_spherical_task(config.servo)) {
      spherical.emplace(config.servo.law, config.servo.law_params, config.servo.switching, target.robot_T_cam,
                        config.servo.switching_replan_offset, config.servo.switching_replan_distance);
    }
  }

  std::unique_ptr<MotionEstimator> motion;
  vision::LandmarkTracker tracker;
  laser::ObstacleModel obstacles;
  std::unique_ptr<control::ServoLaw> law;     // the goal task's law, unless it runs as `spherical`
  std::optional<SphericalGoalTask> spherical;  // the goal task on sphere points (spherical_goal_task.hpp)
  laser::Footprint footprint;          // the robot's body: the emergency check
  laser::Footprint guarded_footprint;  // with the prediction margin: what motion prediction checks
  std::vector<Eigen::Vector2d> desired_points;  // s*: the reference corners, normalized

  bool docking = false;                 // the goal-reaching law's final approach is under way
  control::ErrorGrowthStop growth_stop;  // the stop of the laws that have none of their own

  std::optional<double> last_stamp;
  std::optional<double> last_scan_stamp;
  geometry::Pose2 odom_T_scan;  // the robot when the obstacle model's scan was taken
  laser::FrozenScanDetector frozen_scans;
  geometry::Pose2 odom_T_robot_at_last_scan;  // to tell whether the robot moved between two scans
  Command last_command;

  // The avoidance under way: its blender (one per avoidance, so that each starts afresh), the obstacle's
  // closest boundary point in the odometry frame (to find it again in the next scans) and, for the
  // straight-line rule, the line towards the target and whether the rule has released the robot.
  std::optional<control::AvoidanceBlender> blender;
  std::optional<Eigen::Vector2d> avoided_point_odom;
  Eigen::Vector2d line_point = Eigen::Vector2d::Zero();
  Eigen::Vector2d line_direction = Eigen::Vector2d::UnitX();
  bool released = false;
  double released_lambda = 0.0;
  // A blocked avoidance (another obstacle or a wall across the envelope: the emergency check holds the robot)
  // goes round the other way: the way round of the next blender, and where and when the robot last made
  // progress.
  std::optional<control::Circumnavigation> reversed_direction;
  Eigen::Vector2d progress_point = Eigen::Vector2d::Zero();
  double progress_stamp = 0.0;
};

Navigator::Navigator(const NavigatorConfig& config, const MissionTarget& target)
    : config_((validate(config), config)),
      target_((validate(target), target)),
      behavior_(config_.behavior),
      memory_(target_, config_.memory),
      impl_(std::make_unique<Impl>(config_, target_)) {}

Navigator::~Navigator() = default;

void Navigator::restart() {
  // The tracker is the one part whose construction costs (the detector's multi-scale reference features, the
  // ESM templates); every other part is rebuilt as the constructor builds it, so that nothing of the last
  // mission (stamps, obstacles, the target's memory, the behaviour, an avoidance) survives.
  vision::LandmarkTracker tracker = std::move(impl_->tracker);
  tracker.reset();
  behavior_ = BehaviorMachine(config_.behavior);
  memory_ = TargetMemory(target_, config_.memory);
  impl_ = std::make_unique<Impl>(config_, target_, std::move(tracker));
}

MissionState Navigator::state() const {
  switch (behavior_.behavior()) {
    case Behavior::stop:
      return MissionState::reached;
    case Behavior::failed:
      return MissionState::failed;
    default:
      return MissionState::running;
  }
}

TickReport Navigator::step(const SensorFrame& frame) {
  Impl& s = *impl_;
  if (!std::isfinite(frame.stamp) || (s.last_stamp && frame.stamp <= *s.last_stamp)) {
    throw InputError("Navigator::step: the frame stamp " + std::to_string(frame.stamp) +
                     " s must be finite and after the previous one");
  }
  if (frame.image && (frame.image->empty() || frame.image->type() != CV_8UC1)) {
    throw InputError("Navigator::step: the image must be 8-bit grey");
  }
  const double dt = s.last_stamp ? frame.stamp - *s.last_stamp : config_.safety.prediction.control_period;
  s.last_stamp = frame.stamp;

  TickReport report;
  report.stamp = frame.stamp;
  if (finished()) {
    report.behavior = behavior_.behavior();
    s.last_command = {};
    return report;
  }

  // --- Perception: motion, obstacles, target.
  const MotionEstimate motion = s.motion->update(frame);
  const geometry::Pose2 odom_T_robot = motion.odom_T_robot;
  report.odom_T_robot = odom_T_robot;
  report.stereo_fallback = motion.fallback;

  // A scan no newer than the last one (a hung driver repeating its message) is not new data: the obstacle model
  // keeps the scan where it was taken, and the laser's age keeps growing until a fresh one comes. Nor is a scan
  // with the last one's ranges bit for bit under a new stamp (the obstacles stay where they were measured); a few
  // in a row while the robot moves are a frozen driver, stale however fresh its stamps.
  if (frame.scan && (!s.last_scan_stamp || frame.scan->stamp > *s.last_scan_stamp)) {
    const bool moved = !(odom_T_robot.x == s.odom_T_robot_at_last_scan.x &&
                         odom_T_robot.y == s.odom_T_robot_at_last_scan.y &&
                         odom_T_robot.theta == s.odom_T_robot_at_last_scan.theta);
    laser::validate(*frame.scan);  // InputError before anything of it is kept
    if (s.frozen_scans.update(*frame.scan, moved)) {
      s.obstacles.update(*frame.scan);
      // The scan may be older than the tick: the robot where it was then.
      s.odom_T_scan = geometry::unicycle_motion(odom_T_robot, motion.linear, motion.angular,
                                                std::min(0.0, frame.scan->stamp - frame.stamp));
    }
    s.last_scan_stamp = frame.scan->stamp;
    s.odom_T_robot_at_last_scan = odom_T_robot;
  }
  report.laser_frozen = s.frozen_scans.frozen();
  const bool laser_ok = s.last_scan_stamp && !report.laser_frozen &&
                        frame.stamp - *s.last_scan_stamp <= config_.safety.laser_timeout;
  report.laser_stale = !laser_ok;
  const geometry::Pose2 scan_T_robot = s.odom_T_scan.inverse() * odom_T_robot;
  const geometry::Pose2 robot_T_scan = scan_T_robot.inverse();
  const bool have_obstacles = s.last_scan_stamp.has_value();
  if (have_obstacles) {
    for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
      std::vector<Eigen::Vector2d> points;
      for (const Eigen::Vector2d& p : s.obstacles.spline_control_points(i)) {
        points.push_back(robot_T_scan * p);
      }
      report.obstacle_boundaries.push_back(std::move(points));
    }
  }

  const Eigen::Isometry3d odom_T_cam = geometry::to_isometry3(odom_T_robot) * target_.robot_T_cam;
  std::optional<vision::LandmarkObservation> observation;
  if (frame.image) {
    // The detector is worth running while the target is tracked, never seen, or estimated in view; when the
    // estimate puts it out of view nothing is looked for (and no time is spent).
    const TargetEstimate& previous = memory_.estimate();
    const bool look = !memory_.has_seen() || previous.state == TargetState::visible || !config_.memory.loss_handling ||
                      centre_in_view(previous, target_.camera);
    if (look) {
      observation = s.tracker.update(*frame.image);
      report.detector_ran = observation->detector_ran;
    } else {
      observation = not_looked_for();
      s.tracker.reset();
    }
  }
  const TargetEstimate estimate = memory_.update(observation, odom_T_cam);
  report.target = estimate.state;
  report.plane_distance = estimate.plane_distance;
  report.plane_distance_measured = estimate.plane_distance_measured;
  if (estimate.state == TargetState::visible) {
    report.visible_corners = estimate.corners;
  } else if (estimate.state == TargetState::estimated) {
    report.virtual_corners = estimate.corners;
  }
  if (estimate.state != TargetState::absent) {
    report.target_bearings = estimate.bearings;
  }

  // --- The goal task (visual servoing on the tracked or virtual target).
  const bool has_target = estimate.state != TargetState::absent;
  const auto servo_input = [&](const Eigen::Isometry3d& desired_T_camera,
                               const std::array<Eigen::Vector3d, 4>& cam_corners) {
    control::ServoInput input;
    input.desired_points = s.desired_points;
    input.desired_T_current = desired_T_camera;
    const std::array<Eigen::Vector3d, 4> desired_corners = memory_.corners_in(Eigen::Isometry3d::Identity());
    for (std::size_t i = 0; i < 4; ++i) {
      const Eigen::Vector3d& p = cam_corners[i];
      input.current_points.emplace_back(p.x() / p.z(), p.y() / p.z());
      input.current_depths.push_back(p.z());
      input.desired_depths.push_back(desired_corners[i].z());
    }
    return input;
  };
  const auto all_in_front = [](const std::array<Eigen::Vector3d, 4>& corners) {
    return std::all_of(corners.begin(), corners.end(), [](const Eigen::Vector3d& p) { return p.z() > 1e-3; });
  };
  // The goal task's command for the camera at `desired_T_camera` (a real or predicted pose).
  const auto goal_output = [&](const Eigen::Isometry3d& desired_T_camera) -> control::ServoOutput {
    const std::array<Eigen::Vector3d, 4> corners = memory_.corners_in(desired_T_camera);
    if (s.law->needs_image_points() && !all_in_front(corners)) {
      return {};
    }
    return s.law->compute(servo_input(desired_T_camera, corners));
  };
  // The goal task on sphere points (THESIS §8) for the camera at `desired_T_camera`: `task` is the navigator's
  // own, or a copy in motion prediction. Spherical features: the bearings of the corners there (this tick's
  // tracked pixels lifted, when `measured`); perspective: image points, undefined behind the image plane.
  const auto spherical_output = [&](SphericalGoalTask& task, const Eigen::Isometry3d& desired_T_camera,
                                    bool measured) -> control::ServoOutput {
    const std::array<Eigen::Vector3d, 4> corners = memory_.corners_in(desired_T_camera);
    if (config_.servo.features == FeatureModel::perspective) {
      if (!all_in_front(corners)) {
        return {};
      }
      return task.compute(control::spherical_input(servo_input(desired_T_camera, corners)));
    }
    return task.compute(spherical_target_view(
        corners, memory_.corners_in(Eigen::Isometry3d::Identity()), desired_T_camera,
        measured ? std::optional<std::array<Eigen::Vector3d, 4>>(estimate.bearings) : std::nullopt));
  };
  control::ServoOutput goal;
  if (has_target) {
    report.goal_T_robot = control::goal_T_robot_from_camera(estimate.desired_T_current, target_.robot_T_cam);
    goal = s.spherical ? spherical_output(*s.spherical, estimate.desired_T_current, true)
                       : goal_output(estimate.desired_T_current);
    if (s.law && s.law->has_own_stop()) {
      // Final approach (docking): within a few centimetres the direction to the goal is the position
      // estimate's noise, and the law, which steers along it, swings the robot round. Inside
      // kDockingRadius·stop_distance (latched until twice that) the robot instead drives along its heading
      // to cancel the goal's offset along it while turning to the goal heading; the lateral offset left by
      // the law there is a few millimetres.
      const control::GoalReachingGains& gains = config_.servo.law_params.goal;
      const geometry::Pose2& pose = *report.goal_T_robot;
      const double e = pose.translation().norm();
      const double radius = kDockingRadius * gains.stop_distance;
      s.docking = e < radius || (s.docking && e < 2.0 * radius);
      if (s.docking) {
        goal = docking_command(pose, config_.servo.law_params);
      }
    } else if (!(s.spherical && s.spherical->has_own_stop()) && estimate.state == TargetState::visible) {
      // The laws without a stop of their own stop when the visual error has grown after decreasing (THESIS §6);
      // on spherical features the error is the law's own ‖e‖ of (θ, φ).
      goal.at_goal = s.growth_stop.update(
          config_.servo.features == FeatureModel::spherical
              ? goal.error_norm
              : control::image_point_error(servo_input(estimate.desired_T_current, estimate.cam_corners)));
    }
    if (all_in_front(estimate.cam_corners)) {
      control::ServoInput input = servo_input(estimate.desired_T_current, estimate.cam_corners);
      if (estimate.state == TargetState::visible && estimate.corners) {
        for (std::size_t i = 0; i < 4; ++i) {
          input.current_points[i] = (target_.camera.K_inverse() * (*estimate.corners)[i].homogeneous()).head<2>();
        }
      }
      report.visual_error = control::image_point_error(input);
    }
  }
  report.goal_command = goal.command;

  // --- Motion prediction and collision detection, every tick (THESIS §4 step 4): the goal task's
  // controller simulated from here against every obstacle of the latest scan.
  const bool guard = config_.avoidance.enabled && have_obstacles;
  std::optional<laser::PredictedContact> contact;
  if (guard && has_target) {
    const Eigen::Isometry3d cam_T_robot = target_.robot_T_cam.inverse();
    std::optional<SphericalGoalTask> predicted_task = s.spherical;  // simulated ahead, the real one untouched
    const laser::ControlFunction goal_controller = [&](const geometry::Pose2& scan_T_predicted, double) {
      const Eigen::Isometry3d now_T_predicted =
          cam_T_robot * geometry::to_isometry3(robot_T_scan * scan_T_predicted) * target_.robot_T_cam;
      const Eigen::Isometry3d desired_T_predicted = estimate.desired_T_current * now_T_predicted;
      return predicted_task ? spherical_output(*predicted_task, desired_T_predicted, false).command
                            : goal_output(desired_T_predicted).command;
    };
    contact = laser::predict_collision(scan_T_robot, goal_controller, s.guarded_footprint, s.obstacles.clusters(),
                                       config_.safety.prediction);
    if (contact) {
      report.predicted_collision = PredictedCollision{contact->time, robot_T_scan * contact->point, contact->obstacle};
    }
  }

  // --- Avoidance of the dangerous obstacle (THESIS §5), blended by λ.
  const AvoidanceParams& avoidance = config_.avoidance;
  const laser::EnvelopeDistances envelopes{avoidance.envelopes.d0, avoidance.envelopes.d_plus};
  double lambda = 0.0;
  bool avoiding = false;
  geometry::UnicycleVelocity avoid_command;
  if (guard) {
    // The obstacle: the one being avoided, found again near its last closest point, else the dangerous one.
    std::optional<std::size_t> obstacle;
    if ((s.blender || s.reversed_direction) && s.avoided_point_odom) {
      const Eigen::Vector2d scan_point = s.odom_T_scan.inverse() * *s.avoided_point_odom;
      double best = 0.5;  // [m] the boundary moves less than this between two scans of the same obstacle
      for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
        const double d = (s.obstacles.boundary(i).project(scan_point).point - scan_point).norm();
        if (d < best) {
          best = d;
          obstacle = i;
        }
      }
    } else if (contact) {
      obstacle = contact->obstacle;
    }
    if (obstacle) {
      const geometry::CubicBSpline& boundary = s.obstacles.boundary(*obstacle);
      const geometry::CurveProjection projection = boundary.project(scan_T_robot.translation());
      control::Circumnavigation direction;
      if (s.blender && s.blender->direction()) {
        direction = *s.blender->direction();
      } else if (s.reversed_direction) {
        direction = *s.reversed_direction;
      } else if (report.goal_T_robot) {
        // Go round on the goal's side (THESIS §5), the goal's position coming from the target estimate.
        const Eigen::Vector2d goal_in_robot = report.goal_T_robot->inverse().translation();
        const Eigen::Vector2d goal_direction = scan_T_robot.rotation() * goal_in_robot;
        direction = control::choose_circumnavigation(projection.tangent_angle, projection.signed_distance,
                                                     goal_direction, scan_T_robot.theta);
      } else {
        direction = laser::heading_circumnavigation(boundary, scan_T_robot);
      }
      const laser::ObstacleBoundaryErrors errors =
          laser::obstacle_boundary_errors(boundary, scan_T_robot, direction, envelopes);
      const double v = avoidance.linear_velocity;
      if (avoidance.method == AvoidanceMethod::path_following) {
        avoid_command = {v, control::path_following_omega(v, errors.inner_envelope, avoidance.envelope_gains)};
      } else if (errors.distance > 0.0) {
        // The potentials of every obstacle within d₊ add up (eq. 2.19), each gone round on its own side.
        std::vector<control::ObstacleError> near;
        near.push_back({errors.boundary, direction});
        for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
          if (i == *obstacle) {
            continue;
          }
          const geometry::CubicBSpline& other = s.obstacles.boundary(i);
          const geometry::Circumnavigation side = laser::heading_circumnavigation(other, scan_T_robot);
          const laser::ObstacleBoundaryErrors e = laser::obstacle_boundary_errors(other, scan_T_robot, side, envelopes);
          if (e.distance > 0.0 && e.distance < avoidance.envelopes.d_plus) {
            near.push_back({e.boundary, side});
          }
        }
        avoid_command = control::potential_field_command(near, avoidance.envelopes, avoidance.potential_field);
      }
      if (!s.blender) {
        s.blender.emplace(avoidance.envelopes, avoidance.switching, avoidance.release_step);
        s.reversed_direction.reset();
        s.progress_point = odom_T_robot.translation();
        s.progress_stamp = frame.stamp;
        s.released = false;
        // The straight-line rule's line: from here towards the target's estimated position.
        s.line_point = odom_T_robot.translation();
        s.line_direction = odom_T_robot.rotation() * Eigen::Vector2d::UnitX();
        if (report.goal_T_robot) {
          const Eigen::Vector2d goal_in_robot = report.goal_T_robot->inverse().translation();
          if (goal_in_robot.norm() > 1e-6) {
            s.line_direction = odom_T_robot.rotation() * goal_in_robot.normalized();
          }
        }
      }
      const control::AvoidanceBlender::Decision decision =
          s.blender->update(errors.distance, direction, goal.command.angular, avoid_command.angular);
      lambda = decision.lambda;
      avoiding = decision.avoiding;
      if (avoidance.deactivation == DeactivationRule::straight_line && decision.avoiding) {
        // The thesis's alternative: a virtual line-following law (χ = 0) on odometry, never applied, decides
        // when to leave: |ω_co| > |ω_virtual| with the same sign. λ then ramps down as after an escape.
        const geometry::PathError line_error = geometry::path_error(
            geometry::project_on_line(odom_T_robot.translation(), s.line_point, s.line_direction), odom_T_robot.theta);
        const double omega_virtual = control::path_following_omega(v, line_error, avoidance.line_gains);
        if (!s.released && std::abs(avoid_command.angular) > std::abs(omega_virtual) &&
            avoid_command.angular * omega_virtual > 0.0) {
          s.released = true;
          s.released_lambda = lambda;
        }
        if (s.released) {
          s.released_lambda = std::max(0.0, s.released_lambda - avoidance.release_step);
          lambda = std::min(lambda, s.released_lambda);
          avoiding = lambda > 0.0;
        }
      }
      report.path_error = errors.inner_envelope;
      report.obstacle_distance = errors.distance;
      report.avoided_obstacle = *obstacle;
      report.clockwise = direction == control::Circumnavigation::clockwise;
      s.avoided_point_odom = s.odom_T_scan * errors.closest_point;
    }
    if (!avoiding) {
      s.blender.reset();
      s.avoided_point_odom.reset();
      s.reversed_direction.reset();
      lambda = 0.0;
      avoid_command = {};
    } else if ((odom_T_robot.translation() - s.progress_point).norm() > kProgressDistance) {
      s.progress_point = odom_T_robot.translation();
      s.progress_stamp = frame.stamp;
    } else if (frame.stamp - s.progress_stamp > config_.avoidance.blocked_timeout && s.blender->direction()) {
      // No progress round the obstacle: something (a wall, another obstacle closer than 2 d₊, the thesis's
      // assumption) blocks this way round. The next tick starts an avoidance of the same obstacle the other way.
      s.reversed_direction = *s.blender->direction() == control::Circumnavigation::clockwise
                                 ? control::Circumnavigation::counter_clockwise
                                 : control::Circumnavigation::clockwise;
      s.blender.reset();
      s.progress_point = odom_T_robot.translation();
      s.progress_stamp = frame.stamp;
    }
  }
  report.lambda = lambda;
  report.avoidance_command = avoid_command;

  // --- Re-acquisition: the turn towards the estimated target (eqs. 3.27–3.29).
  control::HeadingCommand heading;
  if (has_target) {
    heading = control::heading_command(estimate.cam_centre, config_.heading);
  }

  // --- Behaviour.
  BehaviorInputs inputs;
  inputs.stamp = frame.stamp;
  inputs.laser_ok = laser_ok || !config_.avoidance.enabled;
  inputs.target = estimate.state;
  inputs.avoiding = avoiding;
  inputs.heading_aligned = has_target && heading.finished;
  inputs.at_goal = goal.at_goal;
  inputs.loss_handling = config_.memory.loss_handling;
  inputs.moving = s.last_command.linear != 0.0 || s.last_command.angular != 0.0;
  const Behavior previous_behavior = behavior_.behavior();
  report.behavior = behavior_.update(inputs);
  if (s.spherical && report.behavior == Behavior::goal_driven && after_detour(previous_behavior)) {
    // The switching scheme planned its steps from where the robot was before the avoidance: plan again.
    s.spherical->restart();
    goal = spherical_output(*s.spherical, estimate.desired_T_current, true);
    report.goal_command = goal.command;
  }
  report.stopped_for_recognition = behavior_.stopped_for_recognition_now();
  report.reacquired = behavior_.reacquired_now();

  // --- Motion: the command of the behaviour, within the base's limits.
  geometry::UnicycleVelocity command;
  switch (report.behavior) {
    case Behavior::search:
      command = {0.0, config_.search.turn_rate};
      break;
    case Behavior::goal_driven:
      command = goal.command;
      break;
    case Behavior::avoid:
    case Behavior::estimate: {
      const geometry::UnicycleVelocity goal_part =
          estimate.state == TargetState::visible || config_.memory.loss_handling ? goal.command : geometry::UnicycleVelocity{};
      command = control::blend(goal_part, avoid_command, lambda);
      break;
    }
    case Behavior::reacquire:
      command = {0.0, heading.angular};
      break;
    case Behavior::recognize:
    case Behavior::stop:
    case Behavior::failed:
    case Behavior::safe_stop:
      command = {};
      break;
  }
  const bool halt = command.linear == 0.0 && command.angular == 0.0;
  command = halt ? command : control::limit_command(command, s.last_command, config_.robot.limits, dt);

  // Last line of defence: a contact predicted under the command about to be sent, sooner than the
  // emergency time, takes away its forward motion; turning in place cannot touch anything with a disk
  // footprint, so the behaviours can still turn the robot out of it.
  if (guard && laser_ok && command.linear != 0.0) {
    const laser::ControlFunction hold = [command](const geometry::Pose2&, double) { return command; };
    laser::CollisionPredictionParams emergency = config_.safety.prediction;
    emergency.horizon = config_.safety.emergency_time;
    if (laser::predict_collision(scan_T_robot, hold, s.footprint, s.obstacles.clusters(), emergency)) {
      command.linear = 0.0;
    }
  }
  report.command = command;
  s.last_command = report.command;
  return report;
}

}  // namespace vsnav::navigation
