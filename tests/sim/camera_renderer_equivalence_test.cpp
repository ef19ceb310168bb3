// The renderer draws what a plain per-pixel ray caster of the same scene draws (tests/sim/reference_renderer.*:
// one ray per pixel, SceneShading's point functions): on poses of the thesis room and of a cluttered room,
// every pixel within 1 grey level, except on silhouettes, where the renderer blends surfaces by the fraction
// of the pixel they cover (poster edges, the lines where walls meet floor and ceiling) and the reference
// shows whichever surface the pixel's centre sees.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "sim/reference_renderer.hpp"
#include "sim/test_worlds.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/sim/camera_renderer.hpp"
#include "vsnav/sim/procedural_texture.hpp"
#include "vsnav/sim/scenario.hpp"

namespace {

using vsnav::geometry::deg_to_rad;
using vsnav::geometry::PinholeCamera;
using vsnav::geometry::Pose2;
using vsnav::sim::CameraRenderer;
using vsnav::sim::LevelCameraPose;
using vsnav::sim::World;
using vsnav::sim::testworlds::kCamera;
using vsnav::testutil::ReferenceRenderer;
using vsnav::testutil::ReferenceView;

struct Comparison {
  int off_silhouette = 0;         // pixels whose 3 × 3 neighbourhood sees one surface only
  int beyond_one_off_silhouette = 0;  // ... of which differ by more than 1 grey level
  double largest_off_silhouette = 0.0;  // [grey]
  std::string first_differences;        // where, for the failure message
};

// A pixel is on a silhouette when a pixel of its 3 × 3 neighbourhood (also beyond the image border) sees
// another surface.
bool on_silhouette(const ReferenceView& reference, int u, int v) {
  const int id = reference.surface_at(u, v);
  for (int dv = -1; dv <= 1; ++dv) {
    for (int du = -1; du <= 1; ++du) {
      if (reference.surface_at(u + du, v + dv) != id) {
        return true;
      }
    }
  }
  return false;
}

Comparison compare(const ReferenceView& reference, const cv::Mat& rendered) {
  Comparison result;
  for (int v = 0; v < rendered.rows; ++v) {
    for (int u = 0; u < rendered.cols; ++u) {
      if (on_silhouette(reference, u, v)) {
        continue;
      }
      ++result.off_silhouette;
      const double difference =
          std::abs(static_cast<double>(reference.grey.at<std::uint8_t>(v, u)) - rendered.at<std::uint8_t>(v, u));
      result.largest_off_silhouette = std::max(result.largest_off_silhouette, difference);
      if (difference > 1.0) {
        if (++result.beyond_one_off_silhouette <= 5) {
          result.first_differences += " (u " + std::to_string(u) + ", v " + std::to_string(v) + "): " +
                                      std::to_string(reference.grey.at<std::uint8_t>(v, u)) + " vs " +
                                      std::to_string(rendered.at<std::uint8_t>(v, u)) + " on surface " +
                                      std::to_string(reference.surface_at(u, v)) + ";";
        }
      }
    }
  }
  return result;
}

void expect_same_images(const World& world, const std::vector<LevelCameraPose>& poses) {
  const CameraRenderer renderer(world, kCamera);
  const ReferenceRenderer reference(world, kCamera);
  cv::Mat reused;  // one buffer across frames, as the simulation renders
  for (const LevelCameraPose& pose : poses) {
    SCOPED_TRACE("pose x " + std::to_string(pose.world_T_camera.x) + " y " + std::to_string(pose.world_T_camera.y) +
                 " theta " + std::to_string(pose.world_T_camera.theta));
    const ReferenceView expected = reference.render_view(pose);
    renderer.render(pose, reused);
    ASSERT_EQ(reused.size(), expected.grey.size());
    ASSERT_EQ(reused.type(), CV_8UC1);
    const Comparison result = compare(expected, reused);
    EXPECT_EQ(result.beyond_one_off_silhouette, 0) << "largest difference " << result.largest_off_silhouette
                                                 << ", reference vs renderer at" << result.first_differences;
    // Silhouettes are lines: most of the image is compared.
    EXPECT_GT(result.off_silhouette, static_cast<int>(0.9 * expected.grey.total()));
  }
}

TEST(CameraRendererEquivalence, DrawsTheThesisRoomAsAPerPixelRayCasterDoes) {
  const World world =
      vsnav::sim::load_scenario(std::filesystem::path(VSNAV_SCENARIOS_DIR) / "thesis_experiment.yaml").world;
  expect_same_images(world, {
                                {Pose2{2.1, -0.1, deg_to_rad(4.0)}, 0.9},    // the start: poster far, box ahead
                                {Pose2{3.0, -0.9, deg_to_rad(35.0)}, 0.9},   // beside the box, poster at the edge
                                {Pose2{5.3, 0.3, 0.0}, 0.9},                 // the goal: poster close and large
                                {Pose2{6.6, 0.2, deg_to_rad(-10.0)}, 0.9},   // poster filling most of the image
                                {Pose2{4.0, 2.0, deg_to_rad(-150.0)}, 0.9},  // looking back into the room
                                {Pose2{1.0, 3.0, deg_to_rad(-60.0)}, 0.4},   // low camera, walls and floor
                            });
}

TEST(CameraRendererEquivalence, DrawsACylinderABoxAndTwoPostersAsAPerPixelRayCasterDoes) {
  World world;
  world.walls = {{{-1.0, -3.0}, {9.0, -3.0}, {9.0, 3.0}, {-1.0, 3.0}, {-1.0, -3.0}}};
  vsnav::sim::Poster goal;
  goal.id = "goal";
  goal.texture = vsnav::sim::make_procedural_poster(7, 558, 735);
  goal.center = {9.0, 0.0, 1.25};
  goal.facing = vsnav::geometry::pi;
  world.posters.push_back(goal);
  vsnav::sim::Poster side;
  side.id = "side";
  side.texture = vsnav::sim::make_procedural_poster(11, 300, 200);
  side.width = 0.9;
  side.height = 0.6;
  side.center = {5.0, 3.0, 1.5};
  side.facing = -0.5 * vsnav::geometry::pi;
  world.posters.push_back(side);
  vsnav::sim::BoxObstacle box;
  box.center = {4.5, 0.1};
  box.size = {0.6, 1.0};
  box.yaw = 0.3;
  box.height = 0.6;
  world.obstacles.emplace_back(box);
  world.obstacles.emplace_back(vsnav::sim::CylinderObstacle{{3.0, -1.0}, 0.3, 1.0});
  world.obstacles.emplace_back(vsnav::sim::CylinderObstacle{{6.0, 1.5}, 0.2, 2.0});
  expect_same_images(world, {
                                {Pose2{1.0, 0.2, 0.05}, 0.9},
                                {Pose2{2.4, -1.2, 0.2}, 0.9},  // the cylinder close up, clipped by the near plane
                                {Pose2{3.0, 1.0, deg_to_rad(70.0)}, 1.2},
                                {Pose2{7.5, -2.0, deg_to_rad(120.0)}, 0.7},
                                {Pose2{8.5, 0.0, 0.0}, 1.25},  // half a metre from the goal poster
                            });
}

}  // namespace
