#pragma once

// The simulated world: walls, posters hung on them, and obstacles standing on the floor. World frame W:
// the floor is the x-y plane, z up (THESIS §1). Everything here is ground truth: the robot's software
// never reads it (DESIGN.md: the world is not the robot's brain).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <string>
#include <variant>
#include <vector>

#include "vsnav/sim/walker.hpp"

namespace vsnav::sim {

/// One straight piece of wall on the floor plan, from `a` to `b` [m].
struct WallSegment {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();  //!< [m] first end
  Eigen::Vector2d b = Eigen::Vector2d::Zero();  //!< [m] second end
};

/// A planar poster hung vertically on a wall. Seen by a viewer who faces it, texture column 0 is the
/// poster's left edge and row 0 its top edge.
struct Poster {
  std::string id;                                   //!< name the mission refers to
  std::string image = "procedural:0";               //!< where the texture came from (file path or procedural:SEED)
  /// 8-bit grey texture, CV_8UC1; empty for a `procedural:SEED` poster read from a scenario, whose texture is
  /// generated where a scene is shaded (poster_texture in scenario.hpp): a scenario can be read, checked and
  /// written without its posters' megapixels
  cv::Mat texture;
  double width = 0.558;                             //!< [m] horizontal size (THESIS §1: 55.8 cm)
  double height = 0.735;                            //!< [m] vertical size (THESIS §1: 73.5 cm)
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  //!< [m] x, y on a wall and the height of its centre
  double facing = 0.0;                              //!< [rad] direction of its normal, pointing into the room

  /// Unit normal on the floor plane, pointing towards whoever can see the poster.
  Eigen::Vector2d normal() const;
  /// Unit direction of the texture's columns, left to right for a viewer facing the poster.
  Eigen::Vector2d right() const;
  /// The corners in W [m]: top-left, top-right, bottom-right, bottom-left (as the viewer sees them).
  std::array<Eigen::Vector3d, 4> corners() const;
};

/// A box standing on the floor: a rectangle of the floor plan extruded to `height`.
struct BoxObstacle {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  //!< [m] centre of its footprint
  Eigen::Vector2d size{0.5, 0.5};                   //!< [m] extent along its own x and y axes
  double yaw = 0.0;                                 //!< [rad] direction of its own x axis in W
  double height = 0.8;                              //!< [m]

  /// Footprint corners [m], counter-clockwise.
  std::array<Eigen::Vector2d, 4> footprint() const;
};

/// A vertical cylinder standing on the floor.
struct CylinderObstacle {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  //!< [m]
  double radius = 0.25;                             //!< [m]
  double height = 1.0;                              //!< [m]
};

using Obstacle = std::variant<BoxObstacle, CylinderObstacle>;

/// Height of an obstacle's top [m].
double obstacle_height(const Obstacle& obstacle);

/// Signed distance [m] from a floor point to an obstacle's footprint: > 0 outside, < 0 inside.
double signed_distance_to_obstacle(const Eigen::Vector2d& point, const Obstacle& obstacle);

/// Whether the floor segment [a, b] crosses an obstacle's footprint.
bool segment_crosses_obstacle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Obstacle& obstacle);

/// Distance [m] from the floor segment [a, b] to an obstacle's footprint (0 when they touch or cross).
double segment_obstacle_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Obstacle& obstacle);

/// Everything the robot's sensors can see.
struct World {
  double wall_height = 2.5;                           //!< [m] height of every wall (and of the ceiling)
  std::vector<std::vector<Eigen::Vector2d>> walls;    //!< polylines on the floor plan [m]
  std::vector<Poster> posters;                        //!< hung on the walls
  std::vector<Obstacle> obstacles;                    //!< standing on the floor
  std::vector<Walker> people;                         //!< walking about (seen as cylinders where they are)
  std::uint64_t texture_seed = 1;                     //!< seed of the wall and floor textures

  /// Every polyline piece as one segment (zero-length pieces left out).
  std::vector<WallSegment> wall_segments() const;

  /// The poster called `id`, or nullptr.
  const Poster* find_poster(const std::string& id) const;
  /// The people as cylinders where they are at `t` [s], in their order.
  std::vector<CylinderObstacle> people_at(double t) const;
  /// This world with its people standing still as the cylinder obstacles `standing` (one per person, where they are
  /// at some time), after the others (what the functions below, which see only `obstacles`, then take into account).
  World with_people_standing(const std::vector<CylinderObstacle>& standing) const;
};

/// Distance [m] from a floor point to the nearest wall or obstacle footprint (negative inside an
/// obstacle); +infinity in an empty world. Subtract the robot's radius for its clearance.
double distance_to_nearest_surface(const World& world, const Eigen::Vector2d& point);

/// Whether the straight 3-D segment from `from` to `to` [m] passes through an obstacle (its footprint and
/// below its top) or a wall (below the wall height). The ends themselves do not count.
bool line_of_sight_blocked(const World& world, const Eigen::Vector3d& from, const Eigen::Vector3d& to);

}  // namespace vsnav::sim
