#include "vsnav/sim/camera_renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/test_worlds.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/se3.hpp"
#include "vsnav/sim/procedural_texture.hpp"

namespace {

using vsnav::geometry::PinholeCamera;
using vsnav::geometry::Pose2;
using vsnav::sim::BoxObstacle;
using vsnav::sim::CameraRenderer;
using vsnav::sim::LevelCameraPose;
using vsnav::sim::SceneAppearance;
using vsnav::sim::World;
using vsnav::sim::testworlds::kCamera;

SceneAppearance flat() {
  SceneAppearance appearance;
  appearance.texture_contrast = 0.0;
  return appearance;
}

double coverage(const cv::Mat& image, int u, int v, double background, double poster) {
  return (image.at<std::uint8_t>(v, u) - background) / (poster - background);
}

// The four corners of a flat white poster on a flat wall, measured from the rendered pixels alone: the
// poster's coverage summed across an edge locates it to a small fraction of a pixel.
std::array<Eigen::Vector2d, 4> measured_corners(const cv::Mat& image, double background) {
  cv::Mat mask = image > (background + 255.0) / 2.0;
  const cv::Rect box = cv::boundingRect(mask);
  const int u_mid = box.x + box.width / 2;
  const int v_mid = box.y + box.height / 2;
  // Vertical edges: a level camera keeps them vertical, so average over the inner rows.
  double left = 0.0, right = 0.0;
  int rows = 0;
  for (int v = box.y + box.height / 4; v < box.y + 3 * box.height / 4; ++v, ++rows) {
    double sum_left = 0.0, sum_right = 0.0;
    for (int u = box.x - 2; u <= u_mid; ++u) sum_left += coverage(image, u, v, background, 255.0);
    for (int u = u_mid + 1; u <= box.x + box.width + 1; ++u) sum_right += coverage(image, u, v, background, 255.0);
    left += u_mid + 0.5 - sum_left;
    right += u_mid + 0.5 + sum_right;
  }
  left /= rows;
  right /= rows;
  // Top and bottom edges: straight lines v = a + b u, fitted over the inner columns.
  const auto fit = [&](bool top) {
    cv::Mat A(0, 2, CV_64F), b(0, 1, CV_64F);
    for (int u = static_cast<int>(std::ceil(left)) + 1; u < static_cast<int>(std::floor(right)) - 1; ++u) {
      double sum = 0.0;
      if (top) {
        for (int v = box.y - 2; v <= v_mid; ++v) sum += coverage(image, u, v, background, 255.0);
      } else {
        for (int v = v_mid + 1; v <= box.y + box.height + 1; ++v) sum += coverage(image, u, v, background, 255.0);
      }
      const double edge = top ? v_mid + 0.5 - sum : v_mid + 0.5 + sum;
      A.push_back(cv::Mat(cv::Matx12d(1.0, u)));
      b.push_back(edge);
    }
    cv::Mat line;
    cv::solve(A, b, line, cv::DECOMP_SVD);
    return cv::Vec2d(line.at<double>(0), line.at<double>(1));
  };
  const cv::Vec2d top = fit(true);
  const cv::Vec2d bottom = fit(false);
  const auto at = [](const cv::Vec2d& line, double u) { return Eigen::Vector2d(u, line[0] + line[1] * u); };
  return {at(top, left), at(top, right), at(bottom, right), at(bottom, left)};
}

TEST(CameraRenderer, PosterCornersMatchTheAnalyticProjectionToHalfAPixel) {
  const World world = vsnav::sim::testworlds::room_with_poster(vsnav::sim::testworlds::flat_texture(255));
  const CameraRenderer renderer(world, kCamera, flat());
  for (const LevelCameraPose pose : {LevelCameraPose{Pose2{3.0, 0.2, 0.1}, 0.9}, LevelCameraPose{Pose2{6.5, -1.5, 0.45}, 1.1},
                                     LevelCameraPose{Pose2{1.0, 1.0, -0.2}, 0.7}}) {
    SCOPED_TRACE(::testing::Message() << "camera at " << pose.world_T_camera.x << ", " << pose.world_T_camera.y);
    const cv::Mat image = renderer.render(pose);
    // The flat wall 30 cm above the poster gives the background grey.
    const Eigen::Vector3d above = world.posters[0].corners()[0] + Eigen::Vector3d(0.0, 0.0, 0.3);
    const auto wall_pixel = kCamera.project(pose.world_T_optical().inverse() * above);
    const double wall_grey = image.at<std::uint8_t>(static_cast<int>(std::lround(wall_pixel->y())),
                                                    static_cast<int>(std::lround(wall_pixel->x())));
    const auto measured = measured_corners(image, wall_grey);
    const auto corners = world.posters[0].corners();
    for (int k = 0; k < 4; ++k) {
      const auto expected = kCamera.project(pose.world_T_optical().inverse() * corners[k]);
      ASSERT_TRUE(expected.has_value());
      EXPECT_NEAR(measured[k].x(), expected->x(), 0.5) << "corner " << k;
      EXPECT_NEAR(measured[k].y(), expected->y(), 0.5) << "corner " << k;
    }
  }
}

TEST(CameraRenderer, MapsThePosterTextureByTheExactHomography) {
  // Left half black, right half white: the boundary is the poster's vertical midline.
  cv::Mat texture(400, 300, CV_8UC1, cv::Scalar(0));
  texture.colRange(150, 300).setTo(255);
  const World world = vsnav::sim::testworlds::room_with_poster(texture);
  const CameraRenderer renderer(world, kCamera, flat());
  const LevelCameraPose pose{Pose2{5.0, 1.5, -0.3}, 0.9};  // seen at an angle: the midline is not centred
  const cv::Mat image = renderer.render(pose);
  const auto middle = kCamera.project(pose.world_T_optical().inverse() * world.posters[0].center);
  const auto right_edge = kCamera.project(pose.world_T_optical().inverse() * world.posters[0].corners()[1]);
  const int v = static_cast<int>(std::lround(middle->y()));
  // Within the poster's white half every pixel is white; the grey ramp across the midline sums to the
  // distance from the midline to the right edge.
  double white = 0.0;
  for (int u = static_cast<int>(middle->x()) - 10; u <= static_cast<int>(right_edge->x()) - 2; ++u) {
    white += image.at<std::uint8_t>(v, u) / 255.0;
  }
  const double measured_midline = static_cast<int>(right_edge->x()) - 2 + 0.5 - white;
  EXPECT_NEAR(measured_midline, middle->x(), 0.1);  // measured 0.035 px; a mip level off by half a texel gave 0.31
}

// Whether the ray of pixel (u, v) meets a box, by a 3-D slab test independent of the renderer's
// column-by-column method.
bool pixel_sees_box(const LevelCameraPose& pose, const BoxObstacle& box, double u, double v, double near) {
  const Eigen::Isometry3d world_T_optical = pose.world_T_optical();
  const Eigen::Vector3d direction = world_T_optical.linear() * kCamera.unproject({u, v});
  const Eigen::Vector3d origin = world_T_optical.translation();
  const Eigen::Matrix3d box_R_world = vsnav::geometry::rotation_z(box.yaw).transpose();
  const Eigen::Vector3d o = box_R_world * (origin - Eigen::Vector3d(box.center.x(), box.center.y(), 0.5 * box.height));
  const Eigen::Vector3d d = box_R_world * direction;
  const Eigen::Vector3d half(0.5 * box.size.x(), 0.5 * box.size.y(), 0.5 * box.height);
  double t_enter = -INFINITY, t_exit = INFINITY;
  for (int axis = 0; axis < 3; ++axis) {
    const double t1 = (-half[axis] - o[axis]) / d[axis];
    const double t2 = (half[axis] - o[axis]) / d[axis];
    t_enter = std::max(t_enter, std::min(t1, t2));
    t_exit = std::min(t_exit, std::max(t1, t2));
  }
  return t_enter <= t_exit && t_exit > near;
}

// Renders `world` with and without `box` and checks that exactly the pixels whose rays meet the box changed,
// and that they all show the box.
void expect_box_hides_exactly_its_pixels(World world, const BoxObstacle& box, const LevelCameraPose& pose,
                                         int min_hidden_poster_pixels) {
  const cv::Mat without = CameraRenderer(world, kCamera, flat()).render(pose);
  world.obstacles.emplace_back(box);
  const cv::Mat with = CameraRenderer(world, kCamera, flat()).render(pose);
  int inside = 0, hidden_poster = 0, wrong_inside = 0, wrong_outside = 0;
  int box_grey = -1;
  for (int v = 0; v < with.rows; ++v) {
    for (int u = 0; u < with.cols; ++u) {
      const int shown = with.at<std::uint8_t>(v, u);
      if (pixel_sees_box(pose, box, u, v, 0.05)) {
        ++inside;
        hidden_poster += without.at<std::uint8_t>(v, u) == 255 ? 1 : 0;
        if (box_grey < 0) box_grey = shown;
        wrong_inside += shown != box_grey ? 1 : 0;  // one visible face, flat: one grey
      } else {
        wrong_outside += shown != without.at<std::uint8_t>(v, u) ? 1 : 0;
      }
    }
  }
  EXPECT_GT(inside, 1000);
  EXPECT_GE(hidden_poster, min_hidden_poster_pixels);
  EXPECT_NE(box_grey, 255);
  // Pixel centres exactly on the silhouette may fall either way by rounding: a handful at most.
  EXPECT_LE(wrong_inside, 5);
  EXPECT_LE(wrong_outside, 5);
}

TEST(CameraRenderer, ABoxBetweenCameraAndPosterHidesExactlyThePixelsItShould) {
  const World world = vsnav::sim::testworlds::room_with_poster(vsnav::sim::testworlds::flat_texture(255));
  BoxObstacle box;
  box.center = {5.0, 0.05};
  box.size = {0.4, 0.4};
  box.height = 1.0;  // taller than the camera: its top is not seen
  expect_box_hides_exactly_its_pixels(world, box, {Pose2{2.0, 0.0, 0.0}, 0.9}, 500);
}

TEST(CameraRenderer, ClipsABoxThatReachesBehindTheCameraAtTheNearPlane) {
  const World world = vsnav::sim::testworlds::room_with_poster(vsnav::sim::testworlds::flat_texture(255));
  BoxObstacle box;
  box.center = {2.0, 0.6};  // x from 0.5 to 3.5: it starts behind the camera at x = 2
  box.size = {3.0, 0.4};
  box.height = 1.2;
  expect_box_hides_exactly_its_pixels(world, box, {Pose2{2.0, 0.0, 0.0}, 0.9}, 0);
}

TEST(CameraRenderer, AnObstacleBehindTheCameraChangesNothing) {
  World world = vsnav::sim::testworlds::room_with_poster(vsnav::sim::testworlds::flat_texture(255));
  const LevelCameraPose pose{Pose2{4.0, 0.0, 0.0}, 0.9};
  const cv::Mat without = CameraRenderer(world, kCamera).render(pose);
  world.obstacles.emplace_back(vsnav::sim::CylinderObstacle{{2.0, 0.0}, 0.5, 1.5});
  const cv::Mat with = CameraRenderer(world, kCamera).render(pose);
  EXPECT_EQ(cv::norm(with, without, cv::NORM_INF), 0.0);
}

TEST(CameraRenderer, TheNearestOfManyObstaclesInARowHidesTheOthers) {
  // Ten tall cylinders straight ahead, listed farthest first: the nearest must cover the others entirely, so
  // (flat shading) the centre column over its silhouette shows one grey.
  World world = vsnav::sim::testworlds::room();
  for (int k = 9; k >= 0; --k) {
    world.obstacles.emplace_back(vsnav::sim::CylinderObstacle{{2.0 + 0.6 * k, 0.0}, 0.2, 1.5});
  }
  const LevelCameraPose pose{Pose2{0.0, 0.0, 0.0}, 0.9};
  const cv::Mat image = CameraRenderer(world, kCamera, flat()).render(pose);
  const int u = 320;
  const auto& k = kCamera.intrinsics();
  const double depth = 2.0 - 0.2;  // the front of the nearest cylinder
  const int top = static_cast<int>(std::ceil(k.vc + k.fv * (0.9 - 1.5) / depth));
  const int bottom = std::min(image.rows - 1, static_cast<int>(std::floor(k.vc + k.fv * 0.9 / depth)));
  for (int v = top; v <= bottom; ++v) {
    EXPECT_EQ(image.at<std::uint8_t>(v, u), image.at<std::uint8_t>(top, u)) << "row " << v;
  }
}

TEST(CameraRenderer, SamePoseGivesBitIdenticalImages) {
  World world = vsnav::sim::testworlds::room_with_poster(vsnav::sim::make_procedural_poster(7, 300, 400));
  world.obstacles.emplace_back(vsnav::sim::CylinderObstacle{{5.0, -1.0}, 0.3, 1.0});
  const CameraRenderer renderer(world, kCamera);
  const LevelCameraPose pose{Pose2{1.0, 0.3, 0.05}, 0.9};
  EXPECT_EQ(cv::norm(renderer.render(pose), CameraRenderer(world, kCamera).render(pose), cv::NORM_INF), 0.0);
}

TEST(CameraRenderer, RejectsACameraAboveTheWalls) {
  const CameraRenderer renderer(vsnav::sim::testworlds::room(), kCamera);
  EXPECT_THROW(renderer.render({Pose2{}, 3.0}), vsnav::InputError);
}

TEST(ProceduralPoster, GivesAFeatureDetectorPlentyAndTheWallsLittle) {
  const cv::Mat poster = vsnav::sim::make_procedural_poster(7, 558, 735);
  EXPECT_EQ(cv::norm(poster, vsnav::sim::make_procedural_poster(7, 558, 735), cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(poster, vsnav::sim::make_procedural_poster(8, 558, 735), cv::NORM_L1), 0.0);
  auto orb = cv::ORB::create(2000);
  std::vector<cv::KeyPoint> poster_points, wall_points;
  orb->detect(poster, poster_points);
  // A view of bare textured walls, floor and ceiling, the size of the camera image.
  const cv::Mat room_view = CameraRenderer(vsnav::sim::testworlds::room(), kCamera).render({Pose2{0.0, 0.0, 0.3}, 0.9});
  orb->detect(room_view, wall_points);
  EXPECT_GT(poster_points.size(), 800u);
  EXPECT_LT(wall_points.size(), poster_points.size() / 10);
}

TEST(CameraEffects, NoiseHasTheConfiguredSigmaAndTheSeedFixesIt) {
  vsnav::sim::CameraConfig config;
  config.noise_sigma = 3.0;
  cv::Mat image(480, 640, CV_8UC1, cv::Scalar(128));
  std::mt19937_64 rng(4);
  vsnav::sim::apply_camera_effects(image, config, 0.0, rng);
  cv::Scalar mean, sigma;
  cv::meanStdDev(image, mean, sigma);
  EXPECT_NEAR(mean[0], 128.0, 0.05);
  EXPECT_NEAR(sigma[0], std::sqrt(9.0 + 1.0 / 12.0), 0.05);  // plus the rounding to whole grey levels
  cv::Mat again(480, 640, CV_8UC1, cv::Scalar(128));
  std::mt19937_64 same(4);
  vsnav::sim::apply_camera_effects(again, config, 0.0, same);
  EXPECT_EQ(cv::norm(image, again, cv::NORM_INF), 0.0);
}

TEST(CameraEffects, ExposureJitterChangesTheBrightnessFromFrameToFrame) {
  vsnav::sim::CameraConfig config;
  config.noise_sigma = 0.0;
  config.exposure_jitter = 0.1;
  std::mt19937_64 rng(8);
  double sum = 0.0, sum_squares = 0.0;
  const int frames = 400;
  for (int k = 0; k < frames; ++k) {
    cv::Mat image(48, 64, CV_8UC1, cv::Scalar(100));
    vsnav::sim::apply_camera_effects(image, config, 0.0, rng);
    const double gain = cv::mean(image)[0] / 100.0;
    sum += gain;
    sum_squares += gain * gain;
  }
  const double mean = sum / frames;
  // 400 frames: the mean is good to 0.1/20 = 0.005; the spread to about 4 %, plus rounding to grey levels.
  EXPECT_NEAR(mean, 1.0, 0.02);
  EXPECT_NEAR(std::sqrt(sum_squares / frames - mean * mean), 0.1, 0.015);
}

TEST(CameraEffects, TurningSmearsAVerticalEdgeOverTheTurnDuringTheShutter) {
  vsnav::sim::CameraConfig config;
  config.noise_sigma = 0.0;
  config.shutter_time = 0.02;
  cv::Mat image(480, 640, CV_8UC1, cv::Scalar(0));
  image.colRange(320, 640).setTo(250);
  std::mt19937_64 rng(1);
  const double turn_rate = 1.0;  // [rad/s]: 0.02 rad during the shutter, 0.02 · 554 ≈ 11 px
  vsnav::sim::apply_camera_effects(image, config, turn_rate, rng);
  int ramp = 0;
  for (int u = 0; u < 640; ++u) {
    const int grey = image.at<std::uint8_t>(240, u);
    ramp += grey > 5 && grey < 245 ? 1 : 0;
  }
  const double expected = turn_rate * config.shutter_time * kCamera.intrinsics().fu;
  EXPECT_NEAR(ramp, expected, 2.0);
}

}  // namespace
