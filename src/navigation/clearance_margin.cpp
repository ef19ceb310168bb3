#include "vsnav/navigation/clearance_margin.hpp"

#include <optional>

#include "vsnav/geometry/unicycle_velocity.hpp"

namespace vsnav::navigation {

Command keep_clearance_margin(const Command& command, const geometry::Pose2& frame_T_robot, double radius,
                              const laser::PointGroups& obstacles, const ClearanceMarginParams& params,
                              const laser::CollisionPredictionParams& prediction) {
  if (command.linear == 0.0 || obstacles.empty()) {
    return command;
  }
  const laser::Footprint grown = laser::Footprint::disk(radius + params.min_clearance);
  laser::CollisionPredictionParams slowdown = prediction;
  slowdown.horizon = params.slowdown_time;
  const laser::ControlFunction hold = [command](const geometry::Pose2&, double) { return command; };
  const std::optional<laser::PredictedContact> contact =
      laser::predict_collision(frame_T_robot, hold, grown, obstacles, slowdown);
  if (!contact) {
    return command;
  }
  Command regulated = command;
  if (contact->time > 0.0) {
    regulated.linear *= contact->time / params.slowdown_time;
    return regulated;
  }
  // Inside the margin already: only a motion that does not bring the body closer.
  const laser::Footprint body = laser::Footprint::disk(radius);
  const double now = laser::least_clearance(frame_T_robot, body, obstacles);
  const geometry::Pose2 next = geometry::integrate_unicycle(frame_T_robot, command, prediction.control_period);
  if (laser::least_clearance(next, body, obstacles) < now) {
    regulated.linear = 0.0;
  }
  return regulated;
}

}  // namespace vsnav::navigation
