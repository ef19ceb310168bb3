#pragma once

// THESIS §4 step 4: collision detection by motion prediction. The robot is simulated with the controller of
// the running task over a horizon; a collision is predicted when its footprint would touch a point of a
// detected obstacle. The obstacle touched first is the dangerous one, selected for avoidance.

#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/geometry/unicycle_velocity.hpp"
#include "vsnav/laser/point_groups.hpp"

namespace vsnav::laser {

/// The region the robot covers, in the robot frame (x forward, y left; origin between the wheels).
class Footprint {
 public:
  /// A disk of `radius` [m] > 0 centred on the robot's origin.
  static Footprint disk(double radius);
  /// A simple polygon (≥ 3 vertices, either orientation, non-zero area) in the robot frame [m].
  static Footprint polygon(std::vector<Eigen::Vector2d> vertices);

  /// [m] distance from `robot_point` (robot frame) to the footprint, 0 inside or on it.
  double clearance(const Eigen::Vector2d& robot_point) const;
  /// [m] the largest distance of a footprint point from the robot's origin.
  double reach() const { return reach_; }
  bool is_disk() const { return vertices_.empty(); }
  const std::vector<Eigen::Vector2d>& vertices() const { return vertices_; }  //!< empty for a disk

 private:
  Footprint(double radius, std::vector<Eigen::Vector2d> vertices, double reach)
      : radius_(radius), vertices_(std::move(vertices)), reach_(reach) {}

  double radius_;
  std::vector<Eigen::Vector2d> vertices_;
  double reach_;
};

struct CollisionPredictionParams {
  /// [s] how far ahead the motion is predicted, > 0. The thesis asks for "long enough to stop safely"; 4 s
  /// covers 0.8 m at the 0.2 m/s of its experiments, beyond the outer envelope d₊.
  double horizon = 4.0;
  double control_period = 0.1;     //!< [s] the controller is evaluated every period and held between (T_s), > 0
  double contact_tolerance = 1e-3;  //!< [m] a clearance below this is contact, > 0
};

/// Throws ConfigError (key `<key_path>.<name>`) for a value out of its range.
void validate(const CollisionPredictionParams& params, std::string_view key_path = "laser.collision");

/// What the controller of the running task would command at a predicted pose and time since the start.
using ControlFunction = std::function<geometry::UnicycleVelocity(const geometry::Pose2& frame_T_robot, double time)>;

/// The first predicted contact.
struct PredictedContact {
  double time = 0.0;                                   //!< [s] after the start of the prediction
  Eigen::Vector2d point = Eigen::Vector2d::Zero();     //!< [m] the obstacle point touched
  std::size_t obstacle = 0;                            //!< index of its cluster: the dangerous obstacle
  geometry::Pose2 frame_T_robot;                       //!< the robot's pose at contact
};

/// [m] the least clearance of `footprint` at `frame_T_robot` to the points of `obstacles` (same frame); +inf
/// without points.
double least_clearance(const geometry::Pose2& frame_T_robot, const Footprint& footprint, const PointGroups& obstacles);

/// Simulates the robot from `frame_T_robot` under `control` (zero-order hold over each control period,
/// exact unicycle motion within it) up to the horizon, and returns the first contact of `footprint` with a
/// point of `obstacles` (cluster points in the same frame), or nothing. The motion is advanced
/// conservatively (never farther than the current clearance allows), so thin obstacles are not stepped
/// over and the contact time is exact to the tolerance. Throws InputError for a non-finite pose or a
/// non-finite command; ConfigError for bad params.
std::optional<PredictedContact> predict_collision(const geometry::Pose2& frame_T_robot, const ControlFunction& control,
                                                  const Footprint& footprint, const PointGroups& obstacles,
                                                  const CollisionPredictionParams& params = {});

/// The same with the obstacles moving (issue #23: people predicted along their tracked velocity): group g of
/// `obstacles` at `velocities[g]` [m/s] in the same frame, each of its points at p + v t at time t of the
/// prediction; the contact's point is where it has moved to. `velocities` has one per group, or none (all still).
/// Throws InputError for another count or a non-finite velocity.
std::optional<PredictedContact> predict_collision(const geometry::Pose2& frame_T_robot, const ControlFunction& control,
                                                  const Footprint& footprint, const PointGroups& obstacles,
                                                  std::span<const Eigen::Vector2d> velocities,
                                                  const CollisionPredictionParams& params = {});

}  // namespace vsnav::laser
