#include "vsnav/navigation/contact_prediction.hpp"

#include <cstddef>
#include <vector>

namespace vsnav::navigation {

namespace {

// [m] a remembered point this close to a cluster of the scan is of the same obstacle (the avoidance's
// reassociation radius: an obstacle's boundary moves less between scans, two obstacles are further apart).
constexpr double kSameObstacleDistance = 0.5;

// The cluster of `clusters` with a point nearest `point`, within kSameObstacleDistance.
std::optional<std::size_t> cluster_near(const laser::PointGroups& clusters, const Eigen::Vector2d& point) {
  std::optional<std::size_t> nearest;
  double best = kSameObstacleDistance * kSameObstacleDistance;
  for (std::size_t i = 0; i < clusters.size(); ++i) {
    for (const Eigen::Vector2d& other : clusters[i]) {
      if ((other - point).squaredNorm() < best) {
        best = (other - point).squaredNorm();
        nearest = i;
      }
    }
  }
  return nearest;
}

}  // namespace

std::optional<laser::PredictedContact> predict_contact(const ObstacleView& view, const laser::ControlFunction& control,
                                                       const laser::Footprint& footprint,
                                                       const laser::CollisionPredictionParams& params,
                                                       laser::PointGroups& buffer) {
  const laser::PointGroups& clusters = view.obstacles->clusters();
  if (view.remembered && !view.remembered->empty()) {
    buffer.clear();
    for (std::size_t i = 0; i < clusters.size(); ++i) {
      buffer.add_group(clusters[i]);
    }
    buffer.add_group(view.remembered->all_points());
    std::vector<Eigen::Vector2d> velocities(view.velocities.begin(), view.velocities.end());
    if (!velocities.empty()) {
      velocities.emplace_back(Eigen::Vector2d::Zero());  // what the memory keeps stands still
    }
    std::optional<laser::PredictedContact> contact =
        laser::predict_collision(view.scan_T_robot, control, footprint, buffer, velocities, params);
    if (!contact || contact->obstacle < clusters.size()) {
      return contact;
    }
    if (const std::optional<std::size_t> obstacle = cluster_near(clusters, contact->point)) {
      contact->obstacle = *obstacle;
      return contact;
    }
  }
  return laser::predict_collision(view.scan_T_robot, control, footprint, clusters, view.velocities, params);
}

Command reacquisition_command(const control::HeadingCommand& heading, const ObstacleView& view,
                              const laser::Footprint& footprint, const laser::CollisionPredictionParams& params,
                              laser::PointGroups& buffer) {
  const Command arc{heading.linear, heading.angular};
  if (arc.linear == 0.0) {
    return arc;
  }
  const laser::ControlFunction hold = [arc](const geometry::Pose2&, double) { return arc; };
  const std::optional<laser::PredictedContact> contact = predict_contact(view, hold, footprint, params, buffer);
  if (!contact) {
    return arc;
  }
  // Slower the sooner the arc, held, touches: the same turn rate on a tighter arc, on the spot at contact.
  return {arc.linear * contact->time / params.horizon, arc.angular};
}

}  // namespace vsnav::navigation
