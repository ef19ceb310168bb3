#pragma once

// Behaviour generation (THESIS §7): which behaviour runs, from what perception and estimation report. The
// flow of the thesis, recognize → goal-driven; collision predicted → avoid (target visible) or estimate
// (target lost); obstacle avoided → re-acquire (turn towards the estimated target) → goal-driven → stop at
// the goal, plus what a real robot also needs: search when the target was never seen, give up after a
// timeout, stop safely when the laser goes quiet. Motion prediction and collision detection run every tick
// whatever the behaviour (the Navigator does them); this machine only decides.

#include <optional>
#include <string>

#include "vsnav/navigation/tick_report.hpp"

namespace vsnav::navigation {

struct BehaviorParams {
  double search_timeout = 30.0;  //!< [s] searching this long without seeing the target fails the mission, > 0
  double lost_timeout = 60.0;    //!< [s] the target unseen this long after it was seen fails the mission, > 0
};

/// Throws ConfigError (`<key_path>.search_timeout`, …) for a value that is not > 0 and finite.
void validate(const BehaviorParams& params, const std::string& key_path = "behavior");

/// What the rest of the navigator reports to the machine in one tick.
struct BehaviorInputs {
  double stamp = 0.0;            //!< [s] of the tick, non-decreasing
  bool laser_ok = true;          //!< a scan newer than the laser timeout exists
  TargetState target = TargetState::absent;
  bool avoiding = false;         //!< an avoidance of a dangerous obstacle is under way (λ > 0)
  bool heading_aligned = false;  //!< the re-acquisition turn has the estimated target in front (thr_HC)
  bool at_goal = false;          //!< the goal task's stop criterion holds on the tracked target
  bool docked = false;           //!< … and it is the final approach's arrival within tolerance (stops while avoiding)
  bool loss_handling = true;     //!< the target may be estimated while lost (off: the no-loss-handling method)
  bool moving = false;           //!< the robot was commanded to move in the previous tick
  std::optional<std::string> no_way_through;  //!< the avoidance found no way the robot fits through: why
  std::optional<std::string> goal_occupied;   //!< someone stood on the goal longer than the robot waits: why
  std::optional<std::string> goal_unreachable;  //!< the final approach cannot bring the robot within tolerance: why
};

/// State is real here: the behaviour under way, the one to resume after a safe stop, when the target was
/// last seen and when the search began, and the counters of the mission.
class BehaviorMachine {
 public:
  /// Throws ConfigError for invalid parameters.
  explicit BehaviorMachine(const BehaviorParams& params = {});

  /// The behaviour of this tick. After `stop` or `failed` the machine stays there.
  Behavior update(const BehaviorInputs& inputs);

  Behavior behavior() const { return behavior_; }
  bool finished() const { return behavior_ == Behavior::stop || behavior_ == Behavior::failed; }
  /// Why the mission failed (empty unless behavior() is failed).
  const std::string& failure_reason() const { return failure_reason_; }
  /// How often the moving robot stopped to recognize its target (metrics.json `stops_for_recognition`).
  int stops_for_recognition() const { return stops_for_recognition_; }
  /// How often the target was tracked again after a loss (metrics.json `reacquisitions`).
  int reacquisitions() const { return reacquisitions_; }
  /// Whether the target became visible again in the last update after having been lost.
  bool reacquired_now() const { return reacquired_now_; }
  /// Whether the last update entered `recognize` with the robot moving.
  bool stopped_for_recognition_now() const { return stopped_for_recognition_now_; }

 private:
  Behavior decide(const BehaviorInputs& inputs);
  Behavior fail(std::string reason);

  BehaviorParams params_;
  Behavior behavior_ = Behavior::recognize;
  Behavior resume_ = Behavior::recognize;  // what a safe stop interrupted
  bool ever_seen_ = false;
  bool lost_ = false;                      // seen once, not visible now
  double lost_since_ = 0.0;
  double search_since_ = 0.0;
  bool started_ = false;
  std::string failure_reason_;
  int stops_for_recognition_ = 0;
  int reacquisitions_ = 0;
  bool reacquired_now_ = false;
  bool stopped_for_recognition_now_ = false;
};

}  // namespace vsnav::navigation
