#pragma once

// The camera renderer as it was before the speed work of issue #7 (commit 2ef5d03), kept verbatim as the
// oracle of the optimised vsnav::sim::CameraRenderer: the tests compare the two images pixel by pixel and the
// simulator benchmark measures the speed-up against it. Test and benchmark code only.

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "vsnav/geometry/pinhole_camera.hpp"
#include "vsnav/sim/camera_renderer.hpp"
#include "vsnav/sim/world.hpp"

namespace vsnav::testutil {

using sim::LevelCameraPose;
using sim::Obstacle;
using sim::SceneAppearance;
using sim::World;

/// Renders one world through one camera model. Holds the textures it prepared for the world (wall strip,
/// floor tile, poster mip-maps), so build it once and render many frames.
class PreviousCameraRenderer {
 public:
  /// Throws InputError for a skewed camera, an empty poster texture or a bad appearance value.
  PreviousCameraRenderer(const World& world, const geometry::PinholeCamera& camera, const SceneAppearance& appearance = {});

  /// The noise-free view from `pose` (CV_8UC1, camera size). Throws InputError when the camera is not inside
  /// the room's height (0 < height < wall_height).
  cv::Mat render(const LevelCameraPose& pose) const;
  /// The same into `image`, reusing its memory when it already has the right size and type.
  void render(const LevelCameraPose& pose, cv::Mat& image) const;

  const geometry::PinholeCamera& camera() const { return camera_; }

 private:
  struct Wall {
    Eigen::Vector2d a, b;
    double texture_offset;  // [texel] of `a` along the wall strip
    double length;          // [m]
    float shade;            // [1] lighting by orientation
  };
  struct PosterSurface {
    Eigen::Vector2d left, right;   // bottom ends as the viewer sees them, on the floor plan
    Eigen::Vector2d normal;
    double bottom, top;            // [m] heights
    std::vector<cv::Mat> mip;      // CV_32F levels, level 0 = the texture
  };
  struct ObstacleSurface {
    Obstacle shape;
    double height;
    float albedo;
    double texture_offset;  // [texel] where its faces start on the wall strip
  };
  struct ColumnRay;
  struct RowTables;
  struct Candidate;
  struct ColumnScratch;

  void render_column(const LevelCameraPose& pose, const ColumnRay& ray, const RowTables& tables,
                     ColumnScratch& scratch, std::uint8_t* out) const;

  geometry::PinholeCamera camera_;
  SceneAppearance appearance_;
  double wall_height_;
  std::vector<Wall> walls_;
  std::vector<PosterSurface> posters_;
  std::vector<ObstacleSurface> obstacles_;
  cv::Mat wall_strip_;      // CV_8U, transposed: one row per texel along the walls, one column per texel of height
  cv::Mat obstacle_strip_;  // the same for the sides of the obstacles
  cv::Mat floor_tile_;   // CV_8U, periodic, kFloorTile × kFloorTile
  double texel_;         // [m] of wall and floor texels
};

}  // namespace vsnav::testutil
