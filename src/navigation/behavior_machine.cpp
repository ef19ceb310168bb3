#include "vsnav/navigation/behavior_machine.hpp"

#include <utility>

#include "vsnav/navigation/navigation_parameters.hpp"
#include "vsnav/parameter_checks.hpp"

namespace vsnav::navigation {

void validate(const BehaviorParams& params, const std::string& key_path) {
  behavior_parameters().validate(params, key_path);
}

BehaviorMachine::BehaviorMachine(const BehaviorParams& params) : params_(params) { validate(params_); }

Behavior BehaviorMachine::fail(std::string reason) {
  failure_reason_ = std::move(reason);
  behavior_ = Behavior::failed;
  return behavior_;
}

Behavior BehaviorMachine::update(const BehaviorInputs& inputs) {
  reacquired_now_ = false;
  stopped_for_recognition_now_ = false;
  if (finished()) {
    return behavior_;
  }
  const bool first_tick = !started_;
  started_ = true;

  const bool visible = inputs.target == TargetState::visible;
  if (visible) {
    if (lost_) {
      ++reacquisitions_;
      reacquired_now_ = true;
    }
    lost_ = false;
    ever_seen_ = true;
  } else if (ever_seen_ && !lost_) {
    lost_ = true;
    lost_since_ = inputs.stamp;
  }

  if (inputs.no_way_through) {
    return fail(*inputs.no_way_through);
  }
  if (inputs.goal_occupied) {
    return fail(*inputs.goal_occupied);
  }
  if (inputs.goal_unreachable) {
    return fail(*inputs.goal_unreachable);
  }
  if (lost_ && inputs.stamp - lost_since_ > params_.lost_timeout) {
    return fail("the target was lost for more than " + format_number(params_.lost_timeout) +
                " s (behavior.lost_timeout)");
  }
  if (!ever_seen_ && !first_tick && inputs.stamp - search_since_ > params_.search_timeout) {
    return fail("the target was not found within " + format_number(params_.search_timeout) +
                " s of search (behavior.search_timeout)");
  }
  if (first_tick) {
    // Object recognition always comes first (THESIS §7): the detector looks at the first image.
    search_since_ = inputs.stamp;
    behavior_ = Behavior::recognize;
    return behavior_;
  }
  if (!inputs.laser_ok) {
    if (behavior_ != Behavior::safe_stop) {
      resume_ = behavior_;
    }
    behavior_ = Behavior::safe_stop;
    return behavior_;
  }
  if (behavior_ == Behavior::safe_stop) {
    behavior_ = resume_;
  }
  const Behavior next = decide(inputs);
  if (next == Behavior::recognize && behavior_ != Behavior::recognize && inputs.moving) {
    ++stops_for_recognition_;
    stopped_for_recognition_now_ = true;
  }
  behavior_ = next;
  return behavior_;
}

Behavior BehaviorMachine::decide(const BehaviorInputs& inputs) {
  const Behavior previous = behavior_;
  const bool visible = inputs.target == TargetState::visible;
  const bool estimated = inputs.target == TargetState::estimated;
  if (!ever_seen_) {
    // Never seen: turn in place while the detector looks (an avoidance still protects the turn-free search).
    return Behavior::search;
  }
  if (visible && inputs.at_goal && (!inputs.avoiding || inputs.docked)) {
    return Behavior::stop;
  }
  if (inputs.avoiding && (visible || inputs.loss_handling)) {
    return visible ? Behavior::avoid : Behavior::estimate;
  }
  if (visible) {
    return Behavior::goal_driven;
  }
  if (!estimated || !inputs.loss_handling) {
    // Lost and nothing estimates it: stand still and let the detector look again (the thesis's stop), also in
    // the middle of an avoidance: without a goal task the avoidance has nothing to hand back to, and went round
    // its obstacle until the lost timeout.
    return Behavior::recognize;
  }
  // Lost and estimated: after an avoidance turn towards the virtual target (re-acquisition) until it is in
  // front, then servo on it while the detector looks for the real one.
  if (previous == Behavior::avoid || previous == Behavior::estimate) {
    return inputs.heading_aligned ? Behavior::goal_driven : Behavior::reacquire;
  }
  if (previous == Behavior::reacquire) {
    return inputs.heading_aligned ? Behavior::goal_driven : Behavior::reacquire;
  }
  return Behavior::goal_driven;
}

}  // namespace vsnav::navigation
