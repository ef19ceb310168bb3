#pragma once

// A plain per-pixel ray caster of the simulated camera's world, written for clarity: one 3-D ray through the
// centre of every pixel, intersected with the floor, the ceiling, every wall, every obstacle and every
// poster; the nearest surface is shaded by SceneShading's point functions. No column tricks, no incremental
// arithmetic, no anti-aliasing. It is the oracle of vsnav::sim::CameraRenderer (tests/sim/
// camera_renderer_equivalence_test.cpp) and the named baseline of bench/sim_bench.cpp. Test and benchmark
// code only.

#include <cstdint>
#include <opencv2/core/mat.hpp>

#include "vsnav/geometry/pinhole_camera.hpp"
#include "vsnav/sim/camera_renderer.hpp"
#include "vsnav/sim/scene_shading.hpp"
#include "vsnav/sim/world.hpp"

namespace vsnav::testutil {

/// A reference view: the grey image and, per pixel, which surface its ray met (equal ids = the same
/// surface), so that a comparison can tell a silhouette (neighbours on different surfaces) from the inside
/// of a surface.
struct ReferenceView {
  cv::Mat grey;     //!< CV_8UC1
  cv::Mat surface;  //!< CV_32SC1 surface id, with a frame of one pixel round the image: pixel (u, v) at (v + 1, u + 1)
  /// The surface that pixel (u, v) sees, for u ∈ [−1, width], v ∈ [−1, height].
  int surface_at(int u, int v) const { return surface.at<int>(v + 1, u + 1); }
};

class ReferenceRenderer {
 public:
  ReferenceRenderer(const sim::World& world, const geometry::PinholeCamera& camera,
                    const sim::SceneAppearance& appearance = {});

  ReferenceView render_view(const sim::LevelCameraPose& pose) const;
  /// The grey image alone, into `image` (the benchmark's interface).
  void render(const sim::LevelCameraPose& pose, cv::Mat& image) const;

 private:
  struct Shaded {
    double grey;  // [grey] before rounding
    int surface;  // surface id
  };
  Shaded shade_pixel(const sim::LevelCameraPose& pose, double u, double v) const;

  geometry::PinholeCamera camera_;
  sim::SceneAppearance appearance_;
  sim::SceneShading shading_;
};

}  // namespace vsnav::testutil
