#pragma once

// Small worlds shared by the simulator's tests, built in code so that every number is visible.

#include <opencv2/core.hpp>

#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/pinhole_camera.hpp"
#include "vsnav/sim/world.hpp"

namespace vsnav::sim::testworlds {

/// The renderer tests' camera: 640 × 480 px, 60° horizontal field of view.
inline const geometry::PinholeCamera kCamera =
    geometry::PinholeCamera::from_horizontal_fov(640, 480, geometry::deg_to_rad(60.0));

/// A 10 m × 6 m room, x ∈ [−1, 9], y ∈ [−3, 3], walls 2.5 m high, no poster, no obstacle.
inline World room() {
  World world;
  world.wall_height = 2.5;
  world.walls = {{{-1.0, -3.0}, {9.0, -3.0}, {9.0, 3.0}, {-1.0, 3.0}, {-1.0, -3.0}}};
  return world;
}

/// A uniformly grey poster texture.
inline cv::Mat flat_texture(int grey, int width_px = 200, int height_px = 260) {
  return cv::Mat(height_px, width_px, CV_8UC1, cv::Scalar(grey));
}

/// The room with a 0.558 × 0.735 m poster on its far wall (x = 9), centre 1.25 m high, facing −x.
inline World room_with_poster(const cv::Mat& texture) {
  World world = room();
  Poster poster;
  poster.id = "goal";
  poster.texture = texture;
  poster.center = {9.0, 0.0, 1.25};
  poster.facing = 3.141592653589793;
  world.posters.push_back(poster);
  return world;
}

}  // namespace vsnav::sim::testworlds
