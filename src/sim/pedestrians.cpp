#include "vsnav/sim/pedestrians.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "vsnav/error.hpp"

namespace vsnav::sim {

namespace {

// Whether a person of `radius` [m] at `state`, walking, has the robot's disk at `robot` in its way: within the
// notice gap of its body, and ahead of it.
bool robot_in_the_way(const WalkerState& state, double radius, const Eigen::Vector2d& robot, double robot_radius) {
  const double speed = state.velocity.norm();
  const Eigen::Vector2d to_robot = robot - state.position;
  const double distance = to_robot.norm();
  if (speed == 0.0 || distance - radius - robot_radius > Pedestrians::kNoticeGap) {
    return false;
  }
  return to_robot.dot(state.velocity) >= std::cos(Pedestrians::kNoticeHalfAngle) * distance * speed;
}

}  // namespace

Pedestrians::Pedestrians(std::vector<Walker> walkers) : walkers_(std::move(walkers)), delays_(walkers_.size(), 0.0) {
  for (const Walker& walker : walkers_) {
    states_.push_back(walker_state(walker, 0.0));
  }
}

void Pedestrians::advance(double time, const Eigen::Vector2d& robot, double robot_radius) {
  if (!(time >= time_)) {
    throw InputError("Pedestrians::advance: time " + std::to_string(time) + " s is before " + std::to_string(time_) +
                     " s");
  }
  const double step = time - time_;
  time_ = time;
  for (std::size_t i = 0; i < walkers_.size(); ++i) {
    const WalkerState walking = walker_state(walkers_[i], time - delays_[i]);
    if (walkers_[i].attentive && robot_in_the_way(walking, walkers_[i].radius, robot, robot_radius)) {
      delays_[i] += step;  // stays where it was, facing the robot
      states_[i] = {walker_state(walkers_[i], time - delays_[i]).position, Eigen::Vector2d::Zero()};
    } else {
      states_[i] = walking;
    }
  }
}

std::vector<CylinderObstacle> Pedestrians::cylinders() const {
  std::vector<CylinderObstacle> cylinders;
  for (std::size_t i = 0; i < walkers_.size(); ++i) {
    cylinders.push_back({states_[i].position, walkers_[i].radius, walkers_[i].height});
  }
  return cylinders;
}

}  // namespace vsnav::sim
