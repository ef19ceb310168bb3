#pragma once

// The people of a simulation walking (issue #23). Each follows its schedule (walker_state); an attentive one also
// looks where it goes: while the robot stands in its way, within kNoticeGap ahead of it, it waits, and its schedule
// waits with it (it is later by the time it waited). What the robot does decides when they walk on: a run is
// deterministic.

#include <Eigen/Core>
#include <vector>

#include "vsnav/sim/walker.hpp"
#include "vsnav/sim/world.hpp"

namespace vsnav::sim {

class Pedestrians {
 public:
  /// [m] an attentive person stops this far from the robot's body, when the robot is within ±kNoticeHalfAngle of
  /// where it walks.
  static constexpr double kNoticeGap = 0.3;
  static constexpr double kNoticeHalfAngle = 1.0471975511965976;  //!< [rad] 60°

  /// Everyone at time 0, the robot not yet in anyone's way. Throws InputError for a walker walker_state refuses.
  explicit Pedestrians(std::vector<Walker> walkers);

  /// Moves everyone on to `time` [s] (not before the last time), the robot's disk of `robot_radius` [m] at `robot`
  /// [m]: the attentive people it stands in the way of wait. Throws InputError for a time before the last.
  void advance(double time, const Eigen::Vector2d& robot, double robot_radius);

  /// Each person now, in the walkers' order (a waiting one without velocity).
  const std::vector<WalkerState>& states() const { return states_; }
  /// Each person now as a cylinder.
  std::vector<CylinderObstacle> cylinders() const;
  /// [s] how long each has waited for the robot so far.
  const std::vector<double>& waited() const { return delays_; }

 private:
  std::vector<Walker> walkers_;
  std::vector<double> delays_;  // [s] each one's wait so far: it is where its schedule had it that much earlier
  std::vector<WalkerState> states_;
  double time_ = 0.0;
};

}  // namespace vsnav::sim
