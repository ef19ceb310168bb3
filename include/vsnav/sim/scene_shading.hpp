#pragma once

// How every surface of a world looks to the simulated camera, as a function of the point seen: the
// textures generated for the world (one strip of wall texture along all the walls, one along the sides of
// the obstacles, a periodic floor tile, each poster's mip-map) and the shading by orientation and depth.
//
// The point functions define what a pixel whose ray meets that point should be. CameraRenderer draws the
// same thing column by column with incremental arithmetic; the tests' reference ray caster casts one ray
// per pixel and calls these functions, so the two can be compared.

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "vsnav/sim/world.hpp"

namespace vsnav::sim {

/// How the scene looks, independently of the camera.
struct SceneAppearance {
  double texture_contrast = 1.0;  //!< [1] scale of the wall, floor and box texture amplitudes (0 = flat), ≥ 0
  double near_plane = 0.05;       //!< [m] nothing closer than this depth is drawn, > 0
};

/// The textures and shading of one world. Build it once per world; it is immutable afterwards.
class SceneShading {
 public:
  static constexpr double kFloorTexel = 0.02;        //!< [m] of a floor texel
  static constexpr int kFloorTile = 1024;            //!< [texel] the floor tile's period: 20.48 m
  static constexpr double kFloorDetailDepth = 12.0;  //!< [m] the floor texture fades out towards this depth

  /// A wall segment and its stretch of the wall strip.
  struct WallSurface {
    Eigen::Vector2d a, b;   //!< [m] ends on the floor plan
    double texture_offset;  //!< [texel] strip row of `a`
    double length;          //!< [m]
    float shade;            //!< [1] lighting by orientation
  };
  /// A poster as the camera sees it: a vertical rectangle hanging on a wall.
  struct PosterSurface {
    Eigen::Vector2d left, right;  //!< [m] bottom ends as the viewer sees them, on the floor plan
    Eigen::Vector2d normal;       //!< unit normal towards the viewer
    double bottom, top;           //!< [m] heights of its lower and upper edges
    std::vector<cv::Mat> mip;     //!< CV_32F levels, level 0 = the texture, each level half the previous
  };
  /// An obstacle, its albedo and its stretch of the obstacle strip.
  struct ObstacleSurface {
    Obstacle shape;
    double height;          //!< [m]
    float albedo;           //!< [1]
    double texture_offset;  //!< [texel] strip row where its sides start
  };
  /// Floor shading at one depth: grey = offset + gain · (floor tile texel).
  struct FloorShade {
    float gain;    //!< [1]
    float offset;  //!< [grey]
  };

  /// Throws InputError for an empty poster texture, a bad appearance value or a wall height ≤ 0.
  SceneShading(const World& world, const SceneAppearance& appearance);

  double wall_height() const { return wall_height_; }
  /// [m] of a texel of the wall and obstacle strips.
  double texel() const { return texel_; }
  /// CV_8U, one row per texel along all the walls, one column per texel of height from the ceiling down.
  const cv::Mat& wall_strip() const { return wall_strip_; }
  /// The same for the sides of the obstacles.
  const cv::Mat& obstacle_strip() const { return obstacle_strip_; }
  /// CV_8U, periodic, kFloorTile × kFloorTile.
  const cv::Mat& floor_tile() const { return floor_tile_; }
  const std::vector<WallSurface>& walls() const { return walls_; }
  const std::vector<PosterSurface>& posters() const { return posters_; }
  /// The world's obstacles, then its people (where place_people last put them; at t = 0 at first).
  const std::vector<ObstacleSurface>& obstacles() const { return obstacles_; }
  /// Moves the people (World::people_at, one per person of the world). Throws InputError for another count.
  void place_people(const std::vector<CylinderObstacle>& people);

  /// [grey] a wall at position s ∈ [0, 1] along it (0 at `a`) and height z [m]: bilinear in the strip.
  double wall_grey(const WallSurface& wall, double s, double z) const;
  /// [grey] the ceiling at depth [m] along the optical axis (infinite: its far mean).
  static double ceiling_grey(double depth);
  /// The floor's shading at depth [m]: darker with depth, the texture fading out where it would alias.
  static FloorShade floor_shade(double depth);
  /// [grey] the floor at `point` [m] seen at `depth` [m]: bilinear in the periodic tile.
  double floor_grey(const Eigen::Vector2d& point, double depth) const;
  /// [grey] where the floor of an open world meets the horizon (infinitely far).
  static double horizon_grey();
  /// [1] an obstacle side's lighting: its albedo times the orientation of its outward normal to the light.
  static float obstacle_side_shade(const ObstacleSurface& obstacle, const Eigen::Vector2d& outward_normal);
  /// [m] position of `point` on the obstacle's outline, where its side texture is read.
  static double obstacle_side_position(const ObstacleSurface& obstacle, const Eigen::Vector2d& point);
  /// [grey] an obstacle's side at `point` on its outline [m], height z [m], seen through a side of normal
  /// `outward_normal`: nearest texel of the strip.
  double obstacle_side_grey(const ObstacleSurface& obstacle, const Eigen::Vector2d& point,
                            const Eigen::Vector2d& outward_normal, double z) const;
  /// [grey] an obstacle's top (lit from the ceiling, uniform).
  static double obstacle_top_grey(const ObstacleSurface& obstacle);
  /// The mip level [0, levels − 1] for a footprint of `s_per_pixel` and `t_per_pixel` (texture coordinates
  /// in [0, 1] per image pixel, horizontally and vertically): log2 of the larger rate in texels per pixel.
  static double poster_mip_level(const PosterSurface& poster, double s_per_pixel, double t_per_pixel);
  /// [grey] a poster at texture coordinates (s, t) ∈ [0, 1]² (s from its left edge, t from its top edge):
  /// bilinear in the two mip levels around `level`, blended between them (trilinear).
  static double poster_grey(const PosterSurface& poster, double s, double t, double level);

 private:
  double wall_height_;
  double texel_;
  std::vector<WallSurface> walls_;
  std::vector<PosterSurface> posters_;
  std::vector<ObstacleSurface> obstacles_;
  std::size_t first_person_ = 0;  // obstacles_[first_person_ ...] are the people
  cv::Mat wall_strip_;
  cv::Mat obstacle_strip_;
  cv::Mat floor_tile_;
};

}  // namespace vsnav::sim
