#include "vsnav/sim/walker.hpp"

#include <cmath>
#include <string>

#include "vsnav/error.hpp"

namespace vsnav::sim {

namespace {

// The waypoints in the order the walker visits them: the path once, or with `repeat` one period of going there
// and back (the first waypoint of the next period closes it).
std::vector<std::size_t> visiting_order(const Walker& walker) {
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < walker.path.size(); ++k) {
    order.push_back(k);
  }
  if (walker.repeat && walker.path.size() > 1) {
    for (std::size_t k = walker.path.size() - 1; k-- > 0;) {
      order.push_back(k);
    }
  }
  return order;
}

}  // namespace

WalkerState walker_state(const Walker& walker, double t) {
  if (walker.path.empty()) {
    throw InputError("walker_state: a walker needs at least one waypoint");
  }
  if (!(walker.speed > 0.0 && std::isfinite(walker.speed))) {
    throw InputError("walker_state: the walking speed must be > 0 m/s (got " + std::to_string(walker.speed) + ")");
  }
  if (!walker.pause_s.empty() && walker.pause_s.size() != walker.path.size()) {
    throw InputError("walker_state: pause_s has " + std::to_string(walker.pause_s.size()) +
                     " entries for a path of " + std::to_string(walker.path.size()) + " waypoints");
  }
  const auto pause_at = [&](std::size_t k) { return walker.pause_s.empty() ? 0.0 : walker.pause_s[k]; };
  const std::vector<std::size_t> order = visiting_order(walker);
  double period = 0.0;
  for (std::size_t i = 0; i + 1 < order.size(); ++i) {
    period += pause_at(order[i]) + (walker.path[order[i + 1]] - walker.path[order[i]]).norm() / walker.speed;
  }
  double elapsed = t - walker.start_s;
  if (!(elapsed > 0.0) || order.size() < 2) {
    return {walker.path.front(), Eigen::Vector2d::Zero()};
  }
  if (walker.repeat && period > 0.0) {
    elapsed = std::fmod(elapsed, period);
  }
  for (std::size_t i = 0; i + 1 < order.size(); ++i) {
    const Eigen::Vector2d& from = walker.path[order[i]];
    if (elapsed < pause_at(order[i])) {
      return {from, Eigen::Vector2d::Zero()};
    }
    elapsed -= pause_at(order[i]);
    const Eigen::Vector2d leg = walker.path[order[i + 1]] - from;
    const double walk_time = leg.norm() / walker.speed;
    if (elapsed < walk_time) {
      const Eigen::Vector2d velocity = walker.speed * leg.normalized();
      return {from + elapsed * velocity, velocity};
    }
    elapsed -= walk_time;
  }
  return {walker.path[order.back()], Eigen::Vector2d::Zero()};
}

}  // namespace vsnav::sim
