#pragma once

// The navigator (DESIGN.md's data flow): one SensorFrame in, one Command out, and a TickReport of
// everything it used. It knows nothing about where frames come from (simulator, ROS node, log replay).
//
// One tick is a sequence of stages (THESIS §7's diagram), each owning its state:
//   sense        motion estimate (wheel or stereo visual odometry) · obstacles of the latest scan with new data
//                and the laser's health (ObstacleSensing, LaserWatchdog) · the target, tracked by the landmark
//                tracker or estimated by the target memory while lost (TargetSensing)
//   goal task    visual servoing on the tracked or virtual target (GoalTask: a point law, the spherical task,
//                the final approach, the error-growth stop)
//   prediction   the goal task's controller simulated over the horizon against every obstacle (THESIS §4
//                step 4), every tick whatever the behaviour; the obstacle touched first is the dangerous one
//   avoidance    going round the dangerous obstacle, blended by λ (AvoidanceTask), and the re-acquisition turn
//   behaviour    the behaviour machine decides (recognize, search, goal-driven, avoid, estimate, re-acquire,
//                stop, failed, safe-stop), and its command is chosen (behavior_command)
//   safety       the base's limits, and the emergency prediction on the command about to be sent (SafetyGuard)

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "vsnav/control/avoidance_blending.hpp"
#include "vsnav/control/servo_law.hpp"
#include "vsnav/laser/collision_prediction.hpp"
#include "vsnav/laser/obstacle_model.hpp"
#include "vsnav/navigation/behavior_machine.hpp"
#include "vsnav/navigation/mission_target.hpp"
#include "vsnav/navigation/motion_estimate.hpp"
#include "vsnav/navigation/navigator_config.hpp"
#include "vsnav/navigation/route.hpp"
#include "vsnav/navigation/target_memory.hpp"
#include "vsnav/navigation/tick_report.hpp"
#include "vsnav/vision/landmark_tracker.hpp"

namespace vsnav::navigation {

/// How a mission ended, as far as the navigator knows.
enum class MissionState {
  running,  //!< not finished
  reached,  //!< the goal task stopped at the goal on the tracked target
  failed,   //!< given up: failure_reason() says why
};

std::string_view to_string(MissionState state);

class Navigator {
 public:
  /// Throws ConfigError for an invalid configuration, InputError for an invalid target.
  Navigator(const NavigatorConfig& config, const MissionTarget& target);
  /// A route's repeat: the key views of `route` in turn, each intermediate one passed without stopping, the last
  /// docked at (docs/navigation.md, "Routes"); `robot` gives the camera and the mounts (its reference is not
  /// used). Throws as above, and InputError naming the key view for an invalid route.
  Navigator(const NavigatorConfig& config, const MissionTarget& robot, const Route& route);
  ~Navigator();
  Navigator(const Navigator&) = delete;
  Navigator& operator=(const Navigator&) = delete;

  /// One tick. Throws InputError for a stamp that is not finite or not after the previous one, and for a
  /// scan or image that cannot be interpreted; everything else (no image, no scan, the target lost) is a
  /// normal event reported in the TickReport. After the mission finished, returns a zero command.
  TickReport step(const SensorFrame& frame);

  /// Starts a new mission with the same configuration and target: the navigator behaves from here on exactly
  /// as a newly constructed one (the same reports for the same frames, any stamp accepted as the first), but
  /// keeps the reference model its construction spent its time on (the detector's features, the ESM
  /// templates). After a mission that reached its goal or failed, or a reset of the robot's odometry.
  void restart();

  bool finished() const { return state() != MissionState::running; }
  MissionState state() const;
  /// Why the mission failed (empty while it has not); on a route, with the leg it failed on first.
  const std::string& failure_reason() const;
  const BehaviorMachine& behavior_machine() const;
  const TargetMemory& target_memory() const;
  const NavigatorConfig& config() const { return config_; }

 private:
  struct Impl;
  NavigatorConfig config_;
  MissionTarget target_;  // of the first leg of a route
  Route route_;           // no key views for a mission to one goal
  std::unique_ptr<Impl> impl_;
};

}  // namespace vsnav::navigation
