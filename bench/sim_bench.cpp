// Hot paths of the simulator, each beside a named baseline measured in the same run:
//   CameraRenderer::render (640 × 480, a poster, two obstacles)
//       vs  the renderer before issue #7's speed work (tests/sim/previous_renderer: the same images)
//       vs  a naive per-pixel 3-D ray caster of the same scene (every pixel against every surface)
//       vs  cv::warpPerspective of the poster alone into the image (what the poster costs by the textbook way)
//   CameraRenderer::render near the poster (a third of the image is poster)  vs  the same previous renderer
//   apply_camera_effects (blur, gain, noise)  vs  the same with cv::RNG noise through a float image
//   LaserRayCaster::cast (682 beams, 20 wall segments and two obstacles)
//       vs  brute force: every beam against every segment and obstacle
// Targets (issue #6): rendering ≤ 3 ms and a scan ≤ 50 µs on one core; the table gives the absolute times.
// Run: build/<preset>/bench/vsnav_sim_bench; the ratios follow the table.

#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "ratio_reporter.hpp"
#include "sim/previous_renderer.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/sim/camera_renderer.hpp"
#include "vsnav/sim/laser_simulator.hpp"
#include "vsnav/sim/procedural_texture.hpp"
#include "vsnav/sim/ray_intersection.hpp"

namespace {

using namespace vsnav::sim;
using vsnav::geometry::Pose2;

constexpr double kInf = std::numeric_limits<double>::infinity();

// The thesis room with its poster, a box on the way and a cylinder to the side.
World render_world() {
  World world;
  world.walls = {{{-1.0, -3.0}, {9.0, -3.0}, {9.0, 3.0}, {-1.0, 3.0}, {-1.0, -3.0}}};
  Poster poster;
  poster.id = "goal";
  poster.texture = make_procedural_poster(7, 558, 735);
  poster.center = {9.0, 0.0, 1.25};
  poster.facing = vsnav::geometry::pi;
  world.posters.push_back(poster);
  BoxObstacle box;
  box.center = {4.5, 0.1};
  box.size = {0.6, 1.0};
  box.height = 0.6;
  world.obstacles.emplace_back(box);
  world.obstacles.emplace_back(CylinderObstacle{{3.0, -1.0}, 0.3, 1.0});
  return world;
}

const LevelCameraPose kViewpoint{Pose2{1.0, 0.2, 0.05}, 0.9};
const vsnav::geometry::PinholeCamera kCamera =
    vsnav::geometry::PinholeCamera::from_horizontal_fov(640, 480, vsnav::geometry::deg_to_rad(60.0));

// The end of the approach: the poster 1.5 m ahead fills a third of the image, most pixels are poster texture.
const LevelCameraPose kNearPosterViewpoint{Pose2{7.5, -0.1, 0.0}, 0.9};

template <typename Renderer>
void render_frames(benchmark::State& state, const LevelCameraPose& viewpoint) {
  const Renderer renderer(render_world(), kCamera);
  cv::Mat image;
  for (auto _ : state) {
    renderer.render(viewpoint, image);
    benchmark::DoNotOptimize(image.data);
  }
}

// Each view by the renderer and by the renderer before issue #7's speed work (the tests' oracle, same images).
void BM_RenderCamera(benchmark::State& state) { render_frames<CameraRenderer>(state, kViewpoint); }
BENCHMARK(BM_RenderCamera)->Unit(benchmark::kMillisecond);
void BM_RenderCamera_Baseline_PreviousRenderer(benchmark::State& state) {
  render_frames<vsnav::testutil::PreviousCameraRenderer>(state, kViewpoint);
}
BENCHMARK(BM_RenderCamera_Baseline_PreviousRenderer)->Unit(benchmark::kMillisecond);
void BM_RenderCameraNearPoster(benchmark::State& state) { render_frames<CameraRenderer>(state, kNearPosterViewpoint); }
BENCHMARK(BM_RenderCameraNearPoster)->Unit(benchmark::kMillisecond);
void BM_RenderCameraNearPoster_Baseline_PreviousRenderer(benchmark::State& state) {
  render_frames<vsnav::testutil::PreviousCameraRenderer>(state, kNearPosterViewpoint);
}
BENCHMARK(BM_RenderCameraNearPoster_Baseline_PreviousRenderer)->Unit(benchmark::kMillisecond);

// A frame's sensor effects while turning at 0.5 rad/s: motion blur, exposure, Gaussian noise of σ = 2; now
// and with the textbook noise (cv::RNG normal deviates into a float image, added, converted back: the
// simulator's way before sim/pixel_noise).
template <typename Effects>
void apply_effects(benchmark::State& state, Effects effects) {
  const cv::Mat rendered = CameraRenderer(render_world(), kCamera).render(kViewpoint);
  const CameraConfig config;
  std::mt19937_64 rng(3);
  cv::Mat image;
  for (auto _ : state) {
    rendered.copyTo(image);
    effects(image, config, 0.5, rng);
    benchmark::DoNotOptimize(image.data);
  }
}
void BM_CameraEffects(benchmark::State& state) { apply_effects(state, apply_camera_effects); }
BENCHMARK(BM_CameraEffects)->Unit(benchmark::kMillisecond);
void BM_CameraEffects_Baseline_CvRngNoise(benchmark::State& state) {
  apply_effects(state, [](cv::Mat& image, const CameraConfig& config, double turn_rate, std::mt19937_64& rng) {
    apply_camera_effects(image, CameraConfig{config.width, config.height, config.hfov, config.rate_hz, config.mount,
                                             0.0, config.shutter_time, config.exposure, config.exposure_jitter},
                         turn_rate, rng);  // blur and gain alone
    cv::Mat noisy;
    image.convertTo(noisy, CV_32F);
    cv::Mat noise(image.size(), CV_32F);
    cv::RNG noise_rng(rng());
    noise_rng.fill(noise, cv::RNG::NORMAL, 0.0, config.noise_sigma);
    noisy += noise;
    noisy.convertTo(image, CV_8U);
  });
}
BENCHMARK(BM_CameraEffects_Baseline_CvRngNoise)->Unit(benchmark::kMillisecond);

// Every pixel's 3-D ray against every wall rectangle, the poster and every obstacle; the nearest hit wins.
// Flat shading except the poster, which is sampled bilinearly: less than the renderer draws.
void BM_RenderCamera_Baseline_NaivePerPixelRayCaster(benchmark::State& state) {
  const World world = render_world();
  const auto walls = world.wall_segments();
  const Poster& poster = world.posters[0];
  const auto corners = poster.corners();
  cv::Mat texture;
  poster.texture.convertTo(texture, CV_32F);
  const Eigen::Isometry3d world_T_optical = kViewpoint.world_T_optical();
  const Eigen::Vector3d eye = world_T_optical.translation();
  cv::Mat image(480, 640, CV_8U);
  for (auto _ : state) {
    for (int v = 0; v < 480; ++v) {
      for (int u = 0; u < 640; ++u) {
        const Eigen::Vector3d ray = world_T_optical.linear() * kCamera.unproject({double(u), double(v)});
        const Eigen::Vector2d origin = eye.head<2>();
        const Eigen::Vector2d direction = ray.head<2>();
        double nearest = kInf;
        double grey = ray.z() < 0.0 ? 90.0 : 200.0;  // floor or ceiling
        const double t_floor = ray.z() < 0.0 ? -eye.z() / ray.z() : (world.wall_height - eye.z()) / ray.z();
        nearest = t_floor;
        for (const auto& wall : walls) {
          const auto hit = intersect_ray_segment(origin, direction, wall.a, wall.b);
          const double z = hit ? eye.z() + hit->t * ray.z() : -1.0;
          if (hit && hit->t < nearest && z >= 0.0 && z <= world.wall_height) {
            nearest = hit->t;
            grey = 170.0;
          }
        }
        const auto poster_hit = intersect_ray_segment(origin, direction, corners[3].head<2>(), corners[2].head<2>());
        if (poster_hit && poster_hit->t <= nearest + 1e-6) {
          const double z = eye.z() + poster_hit->t * ray.z();
          const double t = (corners[0].z() - z) / poster.height;
          if (t >= 0.0 && t <= 1.0) {
            const double x = poster_hit->s * (texture.cols - 1);
            const double y = t * (texture.rows - 1);
            const int x0 = std::min(int(x), texture.cols - 2);
            const int y0 = std::min(int(y), texture.rows - 2);
            const double fx = x - x0;
            const double fy = y - y0;
            const float* r0 = texture.ptr<float>(y0);
            const float* r1 = texture.ptr<float>(y0 + 1);
            grey = (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x0 + 1]) + fy * ((1 - fx) * r1[x0] + fx * r1[x0 + 1]);
            nearest = poster_hit->t;
          }
        }
        for (const Obstacle& obstacle : world.obstacles) {
          const auto interval = intersect_ray_obstacle(origin, direction, obstacle);
          if (interval && interval->t_enter > 0.0 && interval->t_enter < nearest) {
            const double z = eye.z() + interval->t_enter * ray.z();
            if (z >= 0.0 && z <= obstacle_height(obstacle)) {
              nearest = interval->t_enter;
              grey = 120.0;
            }
          }
        }
        image.at<std::uint8_t>(v, u) = static_cast<std::uint8_t>(grey);
      }
    }
    benchmark::DoNotOptimize(image.data);
  }
}
BENCHMARK(BM_RenderCamera_Baseline_NaivePerPixelRayCaster)->Unit(benchmark::kMillisecond);

// Only the poster, warped into the image by its pixel homography with OpenCV's bilinear warp.
void BM_RenderCamera_Baseline_WarpPerspectivePosterOnly(benchmark::State& state) {
  const World world = render_world();
  const Poster& poster = world.posters[0];
  const auto corners = poster.corners();
  std::vector<cv::Point2f> source{{0.0f, 0.0f},
                                  {float(poster.texture.cols), 0.0f},
                                  {float(poster.texture.cols), float(poster.texture.rows)},
                                  {0.0f, float(poster.texture.rows)}};
  std::vector<cv::Point2f> target;
  for (const auto& corner : corners) {
    const auto pixel = kCamera.project(kViewpoint.world_T_optical().inverse() * corner);
    target.emplace_back(float(pixel->x()), float(pixel->y()));
  }
  const cv::Mat G = cv::getPerspectiveTransform(source, target);
  cv::Mat image;
  for (auto _ : state) {
    cv::warpPerspective(poster.texture, image, G, cv::Size(640, 480), cv::INTER_LINEAR);
    benchmark::DoNotOptimize(image.data);
  }
}
BENCHMARK(BM_RenderCamera_Baseline_WarpPerspectivePosterOnly)->Unit(benchmark::kMillisecond);

// A room whose outline has 20 wall segments (a 16-sided polygon plus a 4-segment pillar), a box and a cylinder.
World laser_world() {
  World world;
  std::vector<Eigen::Vector2d> outline;
  for (int k = 0; k <= 16; ++k) {
    const double angle = 2.0 * vsnav::geometry::pi * k / 16;
    const double radius = k % 2 == 0 ? 6.0 : 5.0;
    outline.emplace_back(radius * std::cos(angle), radius * std::sin(angle));
  }
  world.walls.push_back(outline);
  world.walls.push_back({{2.0, 2.0}, {2.5, 2.0}, {2.5, 2.5}, {2.0, 2.5}, {2.0, 2.0}});
  BoxObstacle box;
  box.center = {2.0, -1.0};
  world.obstacles.emplace_back(box);
  world.obstacles.emplace_back(CylinderObstacle{{-1.5, 1.0}, 0.3, 1.0});
  return world;
}

const Pose2 kLaserPose{0.3, -0.2, 0.4};

void BM_LaserScan682Beams20Walls(benchmark::State& state) {
  const World world = laser_world();
  LaserConfig config;
  config.range_max = 20.0;
  const LaserRayCaster caster(world, config);
  std::vector<double> ranges;
  for (auto _ : state) {
    caster.cast(kLaserPose, ranges);
    benchmark::DoNotOptimize(ranges.data());
  }
}
BENCHMARK(BM_LaserScan682Beams20Walls)->Unit(benchmark::kMicrosecond);

void BM_LaserScan682Beams20Walls_Baseline_BruteForce(benchmark::State& state) {
  const World world = laser_world();
  LaserConfig config;
  config.range_max = 20.0;
  const auto walls = world.wall_segments();
  std::vector<double> ranges(config.beams);
  for (auto _ : state) {
    for (int i = 0; i < config.beams; ++i) {
      const double angle = kLaserPose.theta - 0.5 * config.fov + i * config.angle_increment();
      const Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
      double range = kInf;
      for (const auto& wall : walls) {
        if (const auto hit = intersect_ray_segment(kLaserPose.translation(), direction, wall.a, wall.b)) {
          range = std::min(range, hit->t);
        }
      }
      for (const Obstacle& obstacle : world.obstacles) {
        if (const auto interval = intersect_ray_obstacle(kLaserPose.translation(), direction, obstacle)) {
          if (interval->t_enter > 0.0) {
            range = std::min(range, interval->t_enter);
          }
        }
      }
      ranges[i] = range > config.range_max ? kInf : range;
    }
    benchmark::DoNotOptimize(ranges.data());
  }
}
BENCHMARK(BM_LaserScan682Beams20Walls_Baseline_BruteForce)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) { return vsnav::bench::run_benchmarks_with_ratios(argc, argv); }
