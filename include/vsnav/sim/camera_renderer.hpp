#pragma once

// The simulated camera: a level pinhole camera (THESIS §1: fixed, looking forward) renders the world into an
// 8-bit grey image, then the sensor's imperfections are added (noise, motion blur, exposure).
//
// Because the camera is level, every vertical edge of the world projects to an image column and every
// column of the image is one ray on the floor plan: the renderer casts one floor-plane ray per column,
// finds the walls, posters and obstacles along it exactly, and fills the column from depths that are linear
// in the row. Posters are sampled by inverse mapping, which is the exact plane homography, with bilinear
// interpolation between mip-map levels and pixel-coverage anti-aliasing of their edges. Obstacles occlude
// whatever lies behind them; anything closer than the near plane is not drawn.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <random>
#include <vector>

#include "vsnav/geometry/pinhole_camera.hpp"
#include "vsnav/geometry/pose2.hpp"
#include "vsnav/sim/scene_shading.hpp"
#include "vsnav/sim/sensor_mount.hpp"
#include "vsnav/sim/world.hpp"

namespace vsnav::sim {

/// The camera as a scenario file describes it.
struct CameraConfig {
  int width = 640;                     //!< [px] image width (THESIS §1: 640 × 480), ≥ 16
  int height = 480;                    //!< [px] image height, ≥ 16
  double hfov = 1.0471975511965976;    //!< [rad] horizontal field of view (60°), in (0, 170°)
  double rate_hz = 15.0;               //!< [Hz] frame rate, > 0
  SensorMount mount{0.1, 0.0, 0.9};    //!< optical centre on the robot; the optical axis looks along robot x
  double noise_sigma = 2.0;            //!< [grey levels] standard deviation of the Gaussian pixel noise, ≥ 0
  double shutter_time = 0.01;          //!< [s] exposure time: turning at ω smears the image by ω·t·f px, ≥ 0
  double exposure = 1.0;               //!< [1] brightness gain (1 = as rendered), in (0, 4]
  double exposure_jitter = 0.0;        //!< [1] standard deviation of a per-frame relative change of the gain (auto-exposure), [0, 0.5]

  /// Throws InputError naming the field when a value is out of its range.
  void validate() const;
  /// Square pixels, principal point at the image centre.
  geometry::PinholeCamera pinhole() const;
};

/// A level camera: its optical axis horizontal along `world_T_camera.theta`, the image rows vertical.
struct LevelCameraPose {
  geometry::Pose2 world_T_camera;  //!< optical centre on the floor plan and heading of the optical axis
  double height = 0.9;             //!< [m] of the optical centre above the floor

  /// The optical frame (z forward, x right, y down) in W.
  Eigen::Isometry3d world_T_optical() const;
};

/// The camera pose for a robot pose and a camera mount (optionally shifted `right` [m] for the right camera
/// of a stereo pair).
LevelCameraPose camera_pose_on_robot(const geometry::Pose2& world_T_robot, const SensorMount& mount, double right = 0.0);

/// Renders one world through one camera model. Holds the textures it prepared for the world (SceneShading:
/// wall strip, floor tile, poster mip-maps), so build it once and render many frames.
class CameraRenderer {
 public:
  /// Throws InputError for a skewed camera, an empty poster texture or a bad appearance value.
  CameraRenderer(const World& world, const geometry::PinholeCamera& camera, const SceneAppearance& appearance = {});

  /// The noise-free view from `pose` (CV_8UC1, camera size). Throws InputError when the camera is not inside
  /// the room's height (0 < height < wall_height).
  cv::Mat render(const LevelCameraPose& pose) const;
  /// The same into `image`, reusing its memory when it already has the right size and type.
  void render(const LevelCameraPose& pose, cv::Mat& image) const;

  /// Moves the world's people to where they are now (World::people_at): the next frames show them there.
  void place_people(const std::vector<CylinderObstacle>& people) { shading_.place_people(people); }

  const geometry::PinholeCamera& camera() const { return camera_; }

 private:
  struct ColumnRay;
  struct RowTables;
  struct Candidate;
  struct ColumnScratch;

  void render_column(const LevelCameraPose& pose, const ColumnRay& ray, const RowTables& tables,
                     ColumnScratch& scratch, std::uint8_t* out) const;

  geometry::PinholeCamera camera_;
  SceneAppearance appearance_;
  SceneShading shading_;  // textures and shading of the world's surfaces
};

/// The imperfections of a real camera, applied to a rendered image in place: horizontal motion blur of
/// |turn_rate|·shutter_time·f_u pixels (a level camera turning about the vertical smears along rows), the
/// exposure gain exposure·(1 + exposure_jitter·N(0, 1)) drawn for this frame, then Gaussian pixel noise.
/// Deterministic given the state of `rng`.
void apply_camera_effects(cv::Mat& image, const CameraConfig& config, double turn_rate, std::mt19937_64& rng);

}  // namespace vsnav::sim
