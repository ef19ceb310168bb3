#pragma once

// The navigator (DESIGN.md's data flow): one SensorFrame in, one Command out, and a TickReport of
// everything it used. It knows nothing about where frames come from (simulator, ROS node, log replay).
//
// One tick:
//   perception   motion estimate (wheel or stereo visual odometry) · obstacle model of the latest scan
//                (THESIS §4) · the poster tracked by the landmark tracker (detector → ESM), which runs while
//                the target is visible or estimated inside the image, and while it was never seen
//   estimation   the target memory: the tracked target, or the virtual one while lost (THESIS §7)
//   prediction   the goal task's controller is simulated over the horizon against every obstacle (THESIS §4
//                step 4), every tick whatever the behaviour; the obstacle touched first is the dangerous one
//   behaviour    the behaviour machine decides (recognize, search, goal-driven, avoid, estimate, re-acquire,
//                stop, failed, safe-stop)
//   motion       the servo law (on image points, or on bearings with servo.features = spherical:
//                spherical_goal_task.hpp), the avoidance (envelope following or potential field) blended by λ
//                (eq. 2.12), the heading controller, the search turn; a last prediction on the command about
//                to be sent takes away its forward speed if it would touch something within the emergency time.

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
  const std::string& failure_reason() const { return behavior_.failure_reason(); }
  const BehaviorMachine& behavior_machine() const { return behavior_; }
  const TargetMemory& target_memory() const { return memory_; }
  const NavigatorConfig& config() const { return config_; }

 private:
  struct Impl;
  NavigatorConfig config_;
  MissionTarget target_;
  BehaviorMachine behavior_;
  TargetMemory memory_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vsnav::navigation
