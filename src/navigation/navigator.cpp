#include "vsnav/navigation/navigator.hpp"

#include <algorithm>
#include <optional>
#include <string>
#include <utility>

#include "vsnav/control/heading_controller.hpp"
#include "vsnav/geometry/se3.hpp"
#include "vsnav/navigation/avoidance_task.hpp"
#include "vsnav/navigation/behavior_command.hpp"
#include "vsnav/navigation/contact_prediction.hpp"
#include "vsnav/navigation/goal_occupancy.hpp"
#include "vsnav/navigation/goal_task.hpp"
#include "vsnav/navigation/obstacle_sensing.hpp"
#include "vsnav/navigation/route_progress.hpp"
#include "vsnav/navigation/seen_motion.hpp"
#include "vsnav/navigation/safety_guard.hpp"
#include "vsnav/navigation/target_sensing.hpp"

namespace vsnav::navigation {

namespace {

// The behaviours after which the switching scheme plans afresh: an avoidance moved the robot off its path.
bool after_detour(Behavior behavior) {
  return behavior == Behavior::avoid || behavior == Behavior::estimate || behavior == Behavior::reacquire;
}

vision::LandmarkTracker make_tracker(const NavigatorConfig& config, const MissionTarget& target) {
  return vision::LandmarkTracker(target.reference_image, target.reference_corners, config.tracker,
                                 vision::PlanarCamera{target.camera.K(), 0.0});
}

// Motion prediction (THESIS §4 step 4): the goal task's controller simulated from here against every obstacle of
// the model and the memory, with the footprint grown by the prediction margin; the obstacle touched first is the
// dangerous one.
std::optional<laser::PredictedContact> predict_goal_collision(const GoalTask& goal, const TargetSighting& sighting,
                                                              const TargetMemory& memory, const ObstacleView& view,
                                                              const laser::Footprint& footprint,
                                                              const laser::CollisionPredictionParams& params,
                                                              laser::PointGroups& buffer) {
  if (sighting.estimate.state == TargetState::absent) {
    return std::nullopt;
  }
  return predict_contact(view, goal.predicted_controller(sighting.estimate, memory, view.scan_T_robot), footprint,
                         params, buffer);
}

std::optional<std::size_t> dangerous_obstacle(const std::optional<laser::PredictedContact>& contact) {
  return contact ? std::optional<std::size_t>(contact->obstacle) : std::nullopt;
}

void report_sensing(TickReport& report, const MotionEstimate& motion, const ObstacleView& obstacles,
                    const TargetSighting& sighting) {
  report.odom_T_robot = motion.odom_T_robot;
  report.stereo_fallback = motion.fallback;
  report.laser_frozen = obstacles.laser.frozen;
  report.laser_stale = !obstacles.laser.ok;
  report.obstacle_boundaries = obstacles.boundaries_in_robot_frame();
  report.tracks = obstacles.tracks_in_robot_frame(motion.odom_T_robot);
  const TargetEstimate& estimate = sighting.estimate;
  report.detector_ran = sighting.detector_ran;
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
}

void report_tasks(TickReport& report, const GoalOutput& goal, const std::optional<laser::PredictedContact>& contact,
                  const ObstacleView& obstacles, const AvoidanceOutput& avoidance) {
  report.goal_T_robot = goal.goal_T_robot;
  report.goal_command = goal.command;
  report.visual_error = goal.visual_error;
  if (contact) {
    report.predicted_collision =
        PredictedCollision{contact->time, obstacles.scan_T_robot.inverse() * contact->point, contact->obstacle};
  }
  report.lambda = avoidance.lambda;
  report.avoidance_command = avoidance.command;
  report.path_error = avoidance.path_error;
  report.obstacle_distance = avoidance.obstacle_distance;
  report.avoided_obstacle = avoidance.obstacle;
  report.clockwise = avoidance.clockwise;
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

// The stages of a tick, each owning its state (THESIS §7's diagram, DESIGN.md's data flow).
struct Navigator::Impl {
  Impl(const NavigatorConfig& config, const MissionTarget& target, vision::LandmarkTracker&& tracker)
      : motion(make_motion_estimator(config.motion, config.stereo, target)),
        obstacles(config.laser, target.robot_T_laser, config.safety,
                  config.tracking.enabled ? std::optional(config.tracking.tracker) : std::nullopt),
        target_sensing(target, config.memory, std::move(tracker)),
        goal(config.servo, target),
        predicted_footprint(laser::Footprint::disk(config.robot.radius + config.safety.prediction_margin)),
        approach_footprint(laser::Footprint::disk(
            config.robot.radius + std::min(config.safety.prediction_margin, config.servo.final_approach.prediction_margin))),
        avoidance(config.avoidance, 2.0 * (config.robot.radius + config.safety.margin.min_clearance)),
        behavior(config.behavior),
        guard(config),
        goal_occupancy(config) {}

  std::unique_ptr<MotionEstimator> motion;
  ObstacleSensing obstacles;
  TargetSensing target_sensing;
  GoalTask goal;
  laser::Footprint predicted_footprint;  // the robot's body grown by the prediction margin
  laser::Footprint approach_footprint;   // the same while docking (servo.final_approach.prediction_margin)
  laser::PointGroups predicted_obstacles;  // the clusters and the memory's points, what motion prediction meets
  AvoidanceTask avoidance;
  BehaviorMachine behavior;
  SafetyGuard guard;
  GoalOccupancy goal_occupancy;
  std::optional<double> last_stamp;
  bool goal_task_drove = true;  // the last tick's command was the goal task's (goal_task_drives)
  // A route's repeat: its progress, each leg's target, and the trackers of the legs not driven now (the one driven
  // is in target_sensing).
  std::optional<RouteProgress> route;
  std::vector<MissionTarget> leg_targets;
  std::vector<std::optional<vision::LandmarkTracker>> idle_trackers;
  std::string route_failure_reason;  // the behaviour machine's, after the leg it failed on

  // Sets up a route: its progress, the legs' targets and their trackers (built here, or taken from `trackers` where
  // a previous mission left them), the first one driven.
  void start_route(const NavigatorConfig& config, const MissionTarget& robot, const Route& taught,
                   std::vector<std::optional<vision::LandmarkTracker>> trackers) {
    route.emplace(taught, config.route);
    idle_trackers = std::move(trackers);
    idle_trackers.resize(taught.key_views.size());
    for (std::size_t leg = 0; leg < taught.key_views.size(); ++leg) {
      leg_targets.push_back(leg_target(robot, taught.key_views[leg]));
      if (leg > 0 && !idle_trackers[leg]) {
        idle_trackers[leg].emplace(make_tracker(config, leg_targets[leg]));
      }
    }
    goal = GoalTask(config.servo, leg_targets.front(), leg_end(config));
  }

  // A leg's key view is docked at when it is the last, or every one is (route.dock_at_each_key); else passed.
  GoalEnd leg_end(const NavigatorConfig& config) const {
    return route->on_last_leg() || config.route.dock_at_each_key ? GoalEnd::dock : GoalEnd::pass;
  }

  // The route's next leg begins: its target sensed (expected where the taught pose puts its key view, until the
  // tracker finds it) and its goal task.
  void begin_leg(const NavigatorConfig& config) {
    const std::size_t leg = route->leg();
    const MissionTarget& target = leg_targets[leg];
    idle_trackers[leg - 1].emplace(std::move(target_sensing).take_tracker());
    target_sensing = TargetSensing(target, config.memory, std::move(*idle_trackers[leg]));
    idle_trackers[leg].reset();
    target_sensing.expect_at(geometry::to_isometry3(*route->odom_T_key()) * target.robot_T_cam,
                             config.route.look_period);
    goal = GoalTask(config.servo, target, leg_end(config));
  }
};

Navigator::Navigator(const NavigatorConfig& config, const MissionTarget& target)
    : config_((validate(config), config)),
      target_((validate(target), target)),
      impl_(std::make_unique<Impl>(config_, target_, make_tracker(config_, target_))) {}

Navigator::Navigator(const NavigatorConfig& config, const MissionTarget& robot, const Route& route)
    : config_((validate(config), config)),
      target_((validate(route), leg_target(robot, route.key_views.front()))),
      route_(route),
      impl_(std::make_unique<Impl>(config_, (validate(target_), target_), make_tracker(config_, target_))) {
  impl_->start_route(config_, robot, route_, {});
}

Navigator::~Navigator() = default;

void Navigator::restart() {
  // The tracker is the one part whose construction costs (the detector's multi-scale reference features, the
  // ESM templates); every other part is rebuilt as the constructor builds it, so that nothing of the last
  // mission (stamps, obstacles, the target's memory, the behaviour, an avoidance) survives.
  if (route_.key_views.empty()) {
    impl_ = std::make_unique<Impl>(config_, target_, std::move(impl_->target_sensing).take_tracker());
    return;
  }
  std::vector<std::optional<vision::LandmarkTracker>> trackers = std::move(impl_->idle_trackers);
  trackers[impl_->route->leg()].emplace(std::move(impl_->target_sensing).take_tracker());
  vision::LandmarkTracker first = std::move(*trackers.front());
  trackers.front().reset();
  impl_ = std::make_unique<Impl>(config_, target_, std::move(first));
  impl_->start_route(config_, target_, route_, std::move(trackers));
}

const BehaviorMachine& Navigator::behavior_machine() const { return impl_->behavior; }

const std::string& Navigator::failure_reason() const {
  return impl_->route ? impl_->route_failure_reason : impl_->behavior.failure_reason();
}

const TargetMemory& Navigator::target_memory() const { return impl_->target_sensing.memory(); }

MissionState Navigator::state() const {
  switch (impl_->behavior.behavior()) {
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
  check_frame(frame, s.last_stamp);
  const double dt = s.last_stamp ? frame.stamp - *s.last_stamp : config_.safety.prediction.control_period;
  s.last_stamp = frame.stamp;
  TickReport report;
  report.stamp = frame.stamp;
  if (finished()) {
    report.behavior = s.behavior.behavior();
    return report;
  }

  // Sense: the robot's motion, the obstacles, the target (tracked, or estimated while lost).
  const MotionEstimate motion = s.motion->update(frame);
  const ObstacleView obstacles = s.obstacles.update(frame.scan, frame.stamp, motion);
  // The base is still executing the last command: where its leading edge is going (the measured speed's sign is
  // noise at rest).
  report.leading_edge_unseen =
      obstacles.seen_space && leading_edge_unseen(s.guard.last_command().linear, config_.robot.radius,
                                                  motion.odom_T_robot, *obstacles.seen_space);
  const TargetSighting sighting =
      s.target_sensing.update(frame.stamp, frame.image, geometry::to_isometry3(motion.odom_T_robot) * target_.robot_T_cam);
  const TargetEstimate& estimate = sighting.estimate;
  const bool has_target = estimate.state != TargetState::absent;

  // The goal task, and its motion predicted against the obstacles every tick whatever the behaviour.
  GoalOutput goal = s.goal.compute(frame.stamp, estimate, s.target_sensing.memory(), s.goal_task_drove);
  if (s.route && goal.goal_T_robot) {
    goal.command = s.route->passing_command(goal.command, *goal.goal_T_robot);  // intermediate key views: passed
  }
  const bool guarded = config_.avoidance.enabled && obstacles.obstacles;
  const std::optional<laser::PredictedContact> contact =
      guarded ? predict_goal_collision(s.goal, sighting, s.target_sensing.memory(), obstacles,
                                       s.goal.docking() ? s.approach_footprint : s.predicted_footprint,
                                       config_.safety.prediction, s.predicted_obstacles)
              : std::nullopt;

  // The avoidance of the dangerous obstacle (on a copy, kept unless the tick ends in a safe stop), and the turn
  // towards the estimated target after it.
  AvoidanceTask avoidance_task = s.avoidance;
  const AvoidanceOutput avoidance =
      guarded ? avoidance_task.update(obstacles, {.stamp = frame.stamp,
                                               .odom_T_robot = motion.odom_T_robot,
                                               .dangerous_obstacle = dangerous_obstacle(contact),
                                               .goal_T_robot = goal.goal_T_robot,
                                               .goal_angular = goal.command.angular})
              : AvoidanceOutput{};
  const control::HeadingCommand heading =
      has_target ? control::heading_command(estimate.cam_centre, config_.heading) : control::HeadingCommand{};

  // Behaviour arbitration.
  BehaviorInputs inputs;
  inputs.stamp = frame.stamp;
  inputs.laser_ok = obstacles.laser.ok || !config_.avoidance.enabled;
  inputs.target = estimate.state;
  inputs.avoiding = avoidance.avoiding;
  inputs.heading_aligned = has_target && heading.finished;
  inputs.at_goal = goal.at_goal && (!s.route || s.route->on_last_leg());  // a route's other key views are passed
  inputs.docked = inputs.at_goal && goal.docked;
  inputs.loss_handling = config_.memory.loss_handling;
  inputs.moving = s.guard.last_command().linear != 0.0 || s.guard.last_command().angular != 0.0;
  inputs.no_way_through = avoidance.no_way_through;
  inputs.goal_unreachable = goal.unreachable;
  s.goal_occupancy.update(frame.stamp, obstacles, motion.odom_T_robot, goal.goal_T_robot,
                          !s.route || s.route->on_last_leg());
  inputs.goal_occupied = s.goal_occupancy.failure(frame.stamp);
  const Behavior previous_behavior = s.behavior.behavior();
  const Behavior behavior = s.behavior.update(inputs);
  if (behavior == Behavior::safe_stop) {
    s.avoidance.pause(dt);
  } else {
    s.avoidance = std::move(avoidance_task);
  }
  if (behavior == Behavior::goal_driven && after_detour(previous_behavior)) {
    goal.command = s.goal.replan(estimate, s.target_sensing.memory()).value_or(goal.command);
  }

  // The behaviour's command, through the safety guard.
  const TaskCommands tasks{.goal = goal.command,
                           .avoidance = avoidance.command,
                           .lambda = avoidance.lambda,
                           .reacquire = guarded ? reacquisition_command(heading, obstacles, s.predicted_footprint,
                                                                        config_.safety.prediction, s.predicted_obstacles)
                                                : Command{heading.linear, heading.angular},
                           .goal_in_blend = estimate.state == TargetState::visible || config_.memory.loss_handling};
  Command wanted = behavior_command(behavior, tasks, config_.search);
  s.goal_task_drove = goal_task_drives(behavior, tasks);
  if (s.route) {
    wanted = s.route->blend(frame.stamp, wanted);  // continuous across a switch of legs
  }
  if (s.goal_occupancy.waiting()) {
    wanted = {};  // for the person on the goal to leave
  }
  report.command = s.guard.command_to_send(wanted, dt, obstacles, avoidance.turning_round);
  report.yielding = s.guard.yielded() || s.goal_occupancy.waiting();

  report_sensing(report, motion, obstacles, sighting);
  report_tasks(report, goal, contact, obstacles, avoidance);
  report.behavior = behavior;
  if (s.route) {
    report.leg = s.route->leg();
    if (behavior == Behavior::failed && s.route_failure_reason.empty()) {
      const std::string& landmark = route_.key_views[report.leg].landmark;
      s.route_failure_reason = "leg " + std::to_string(report.leg + 1) + " of " + std::to_string(s.route->legs()) +
                               (landmark.empty() ? std::string() : " (to the key view of '" + landmark + "')") +
                               ": " + s.behavior.failure_reason();
    }
    if (s.route->update(frame.stamp, goal.goal_T_robot, motion.odom_T_robot, report.command, goal.at_goal)) {
      s.begin_leg(config_);  // from the next tick on
    }
  }
  report.stopped_for_recognition = s.behavior.stopped_for_recognition_now();
  report.reacquired = s.behavior.reacquired_now();
  return report;
}

}  // namespace vsnav::navigation
