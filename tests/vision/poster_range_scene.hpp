#pragma once

// A poster seen from far away, rendered by the simulator: the thesis's 55.8 × 73.5 cm poster on the end wall
// of a long room, the reference image taken 2.5 m in front of it (the random scenarios put the goal 2–3 m
// away), and views from a distance d and a bearing β off the poster's normal, the camera turned towards the
// poster and then `heading_offset` away from it (so that the poster is not always at the image centre). The
// camera is the scenario default (640 × 480, 60°) with its default sensor noise (σ = 2 grey levels).

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <random>
#include <string>

#include "vsnav/geometry/angle.hpp"
#include "vsnav/sim/camera_renderer.hpp"
#include "vsnav/sim/ground_truth.hpp"
#include "vsnav/sim/scenario.hpp"
#include "vsnav/vision/poster_quad.hpp"

namespace vsnav::testutil {

struct PosterRangeView {
  cv::Mat image;         //!< 8-bit grey, with sensor noise
  vision::Quad corners;  //!< [px] the poster's true corners
  bool whole = false;    //!< every corner in front of the camera and inside the image
};

class PosterRangeScene {
 public:
  static constexpr double kPosterX = 15.0;         // [m] the end wall
  static constexpr double kGoalDistance = 2.5;     // [m] of the reference view

  /// `poster_seed`: the procedural texture; `distractor_seed` (≠ 0): a second poster of another texture,
  /// the same size, 1.5 m beside the poster on the same wall.
  explicit PosterRangeScene(std::uint64_t poster_seed = 11, std::uint64_t distractor_seed = 0)
      : world_(make_world(poster_seed, distractor_seed)), renderer_(world_, camera_config_.pinhole()) {
    PosterRangeView goal = view(kGoalDistance, 0.0, 0.0, 0);  // noise-free, as a mission's reference
    reference_ = goal.image;
    reference_corners_ = goal.corners;
  }

  const cv::Mat& reference() const { return reference_; }
  const vision::Quad& reference_corners() const { return reference_corners_; }
  const sim::CameraConfig& camera() const { return camera_config_; }

  /// The camera `distance` [m] from the poster's centre (on the floor plan), `bearing` [rad] off its normal,
  /// looking at it and then turned by `heading_offset` [rad] (> 0: to the left, the poster moves right).
  /// `noise_seed` draws the sensor noise; 0 gives the noise-free render.
  PosterRangeView view(double distance, double bearing, double heading_offset, std::uint64_t noise_seed) const {
    const sim::LevelCameraPose camera_pose = pose(distance, bearing, heading_offset);
    PosterRangeView result;
    result.image = renderer_.render(camera_pose);
    if (noise_seed != 0) {
      std::mt19937_64 rng(noise_seed);
      sim::apply_camera_effects(result.image, camera_config_, 0.0, rng);
    }
    const auto corners = sim::poster_corners_in_image(world_.posters.front(), camera_pose, renderer_.camera());
    result.whole = true;
    for (std::size_t i = 0; i < 4; ++i) {
      result.whole = result.whole && corners[i].has_value() && renderer_.camera().in_image(*corners[i]);
      result.corners[i] = corners[i].value_or(Eigen::Vector2d::Zero());
    }
    return result;
  }

  /// Largest distance [px] between the corners of a detection and the truth.
  static double corner_error(const vision::Quad& found, const vision::Quad& truth) {
    double worst = 0.0;
    for (std::size_t i = 0; i < 4; ++i) {
      worst = std::max(worst, (found[i] - truth[i]).norm());
    }
    return worst;
  }

 private:
  static sim::World make_world(std::uint64_t poster_seed, std::uint64_t distractor_seed) {
    sim::World world;
    world.walls.push_back({{-2.0, -10.0}, {kPosterX, -10.0}, {kPosterX, 10.0}, {-2.0, 10.0}, {-2.0, -10.0}});
    sim::Poster poster;
    poster.id = "goal";
    poster.image = "procedural:" + std::to_string(poster_seed);
    poster.center = {kPosterX, 0.0, 1.2};
    poster.facing = geometry::pi;
    poster.texture = sim::load_poster_texture(poster.image, poster.width, poster.height, ".", "poster");
    world.posters.push_back(poster);
    if (distractor_seed != 0) {
      sim::Poster distractor = poster;
      distractor.id = "distractor";
      distractor.image = "procedural:" + std::to_string(distractor_seed);
      distractor.center.y() = -1.5;
      distractor.texture = sim::load_poster_texture(distractor.image, distractor.width, distractor.height, ".", "poster");
      world.posters.push_back(distractor);
    }
    return world;
  }

  sim::LevelCameraPose pose(double distance, double bearing, double heading_offset) const {
    const Eigen::Vector2d centre(kPosterX, 0.0);
    const Eigen::Vector2d at = centre + distance * Eigen::Vector2d(-std::cos(bearing), std::sin(bearing));
    const Eigen::Vector2d to_poster = centre - at;
    sim::LevelCameraPose camera_pose;
    camera_pose.world_T_camera = {at.x(), at.y(), std::atan2(to_poster.y(), to_poster.x()) + heading_offset};
    camera_pose.height = camera_config_.mount.z;
    return camera_pose;
  }

  sim::CameraConfig camera_config_;
  sim::World world_;
  sim::CameraRenderer renderer_;
  cv::Mat reference_;
  vision::Quad reference_corners_;
};

}  // namespace vsnav::testutil
