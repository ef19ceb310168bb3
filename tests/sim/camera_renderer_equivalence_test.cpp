// The optimised renderer draws the same images as the renderer it replaced (tests/sim/previous_renderer.*,
// kept verbatim): on a few poses of the thesis room and of a cluttered room, every pixel within 1 grey level,
// except where a silhouette edge crosses the pixel and float rounding may move it to the other side.

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "sim/previous_renderer.hpp"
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
using vsnav::testutil::PreviousCameraRenderer;

const PinholeCamera kCamera = PinholeCamera::from_horizontal_fov(640, 480, deg_to_rad(60.0));

// Pixels whose 3 × 3 neighbourhood spans more than this are on an edge of the drawing.
constexpr double kEdgeContrast = 24.0;  // [grey]

struct Comparison {
  int beyond_one = 0;           // pixels differing by more than 1 grey level
  int beyond_one_off_edge = 0;  // ... of which not on an edge of the previous image
  double largest = 0.0;         // [grey]
};

Comparison compare(const cv::Mat& previous, const cv::Mat& optimised) {
  cv::Mat difference;
  cv::absdiff(previous, optimised, difference);
  cv::Mat dilated;
  cv::Mat eroded;
  cv::dilate(previous, dilated, cv::Mat());
  cv::erode(previous, eroded, cv::Mat());
  Comparison result;
  cv::minMaxLoc(difference, nullptr, &result.largest);
  for (int v = 0; v < difference.rows; ++v) {
    for (int u = 0; u < difference.cols; ++u) {
      if (difference.at<std::uint8_t>(v, u) > 1) {
        ++result.beyond_one;
        if (dilated.at<std::uint8_t>(v, u) - eroded.at<std::uint8_t>(v, u) <= kEdgeContrast) {
          ++result.beyond_one_off_edge;
        }
      }
    }
  }
  return result;
}

void expect_same_images(const World& world, const std::vector<LevelCameraPose>& poses) {
  const CameraRenderer optimised(world, kCamera);
  const PreviousCameraRenderer previous(world, kCamera);
  cv::Mat reused;  // one buffer across frames, as the simulation renders
  for (const LevelCameraPose& pose : poses) {
    SCOPED_TRACE("pose x " + std::to_string(pose.world_T_camera.x) + " y " + std::to_string(pose.world_T_camera.y) +
                 " theta " + std::to_string(pose.world_T_camera.theta));
    const cv::Mat expected = previous.render(pose);
    optimised.render(pose, reused);
    ASSERT_EQ(reused.size(), expected.size());
    ASSERT_EQ(reused.type(), CV_8UC1);
    const Comparison result = compare(expected, reused);
    EXPECT_EQ(result.beyond_one_off_edge, 0) << "largest difference " << result.largest;
    // Silhouette pixels that flip: a few per edge at most, far below 0.1 % of the image.
    EXPECT_LE(result.beyond_one, static_cast<int>(0.001 * expected.total())) << "largest " << result.largest;
  }
}

TEST(CameraRendererEquivalence, DrawsTheThesisRoomAsThePreviousRendererDid) {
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

TEST(CameraRendererEquivalence, DrawsACylinderABoxAndTwoPostersAsThePreviousRendererDid) {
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
