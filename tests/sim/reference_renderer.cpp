#include "sim/reference_renderer.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "vsnav/error.hpp"
#include "vsnav/sim/ray_intersection.hpp"

namespace vsnav::testutil {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Surface ids: one per wall segment, poster, obstacle side and obstacle top.
constexpr int kCeiling = 1;
constexpr int kFloor = 2;
constexpr int kWall = 100;
constexpr int kPoster = 10000;
constexpr int kObstacleSide = 20000;
constexpr int kObstacleTop = 30000;

// A 3-D ray from the optical centre, parametrised by its depth Z along the optical axis: p(t) = eye + t·d with
// d = world_R_optical · (x_n, y_n, 1).
struct PixelRay {
  Eigen::Vector3d eye;
  Eigen::Vector3d direction;
  Eigen::Vector2d eye_2d() const { return eye.head<2>(); }
  Eigen::Vector2d direction_2d() const { return direction.head<2>(); }
  double z_at(double t) const { return eye.z() + t * direction.z(); }
};

PixelRay pixel_ray(const sim::LevelCameraPose& pose, const geometry::PinholeCamera& camera, double u, double v) {
  const Eigen::Isometry3d world_T_optical = pose.world_T_optical();
  return {world_T_optical.translation(), world_T_optical.linear() * camera.unproject({u, v})};
}

// Where a ray meets a poster's plane: depth and texture coordinates (s from the left edge, t from the top
// edge), unbounded (outside [0, 1] off the poster).
struct PosterPoint {
  double depth;
  double s;
  double t;
};
std::optional<PosterPoint> poster_point(const sim::SceneShading::PosterSurface& poster, const PixelRay& ray) {
  const Eigen::Vector2d edge = poster.right - poster.left;
  const Eigen::Vector2d d = ray.direction_2d();
  const double denominator = d.x() * edge.y() - d.y() * edge.x();
  if (denominator == 0.0) {
    return std::nullopt;
  }
  const Eigen::Vector2d to_left = poster.left - ray.eye_2d();
  const double depth = (to_left.x() * edge.y() - to_left.y() * edge.x()) / denominator;
  const double s = (to_left.x() * d.y() - to_left.y() * d.x()) / denominator;
  return PosterPoint{depth, s, (poster.top - ray.z_at(depth)) / (poster.top - poster.bottom)};
}

std::uint8_t to_grey(double value) { return static_cast<std::uint8_t>(std::clamp(value + 0.5, 0.0, 255.0)); }

}  // namespace

ReferenceRenderer::ReferenceRenderer(const sim::World& world, const geometry::PinholeCamera& camera,
                                     const sim::SceneAppearance& appearance)
    : camera_(camera), appearance_(appearance), shading_(world, appearance) {}

ReferenceView ReferenceRenderer::render_view(const sim::LevelCameraPose& pose) const {
  if (!(pose.height > 0.0 && pose.height < shading_.wall_height())) {
    throw InputError("reference renderer: the camera must be between floor and ceiling");
  }
  const int width = camera_.width();
  const int height = camera_.height();
  ReferenceView view{cv::Mat(height, width, CV_8UC1), cv::Mat(height + 2, width + 2, CV_32SC1)};
  for (int v = -1; v <= height; ++v) {
    for (int u = -1; u <= width; ++u) {
      const Shaded pixel = shade_pixel(pose, u, v);
      view.surface.at<int>(v + 1, u + 1) = pixel.surface;
      if (u >= 0 && u < width && v >= 0 && v < height) {
        view.grey.at<std::uint8_t>(v, u) = to_grey(pixel.grey);
      }
    }
  }
  return view;
}

void ReferenceRenderer::render(const sim::LevelCameraPose& pose, cv::Mat& image) const {
  image = render_view(pose).grey;
}

ReferenceRenderer::Shaded ReferenceRenderer::shade_pixel(const sim::LevelCameraPose& pose, double u, double v) const {
  const PixelRay ray = pixel_ray(pose, camera_, u, v);
  const double near = appearance_.near_plane;
  const double dz = ray.direction.z();
  const double wall_height = shading_.wall_height();

  // Floor or ceiling: every ray that meets nothing else ends there (or at the horizon).
  double nearest = kInfinity;
  Shaded result{sim::SceneShading::horizon_grey(), kFloor};
  if (dz < 0.0) {
    nearest = -ray.eye.z() / dz;
    result = {shading_.floor_grey(ray.eye_2d() + nearest * ray.direction_2d(), nearest), kFloor};
  } else if (dz > 0.0) {
    nearest = (wall_height - ray.eye.z()) / dz;
    result = {sim::SceneShading::ceiling_grey(nearest), kCeiling};
  }

  // The nearest wall, floor to ceiling.
  double wall_depth = kInfinity;
  const auto& walls = shading_.walls();
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const auto hit = sim::intersect_ray_segment(ray.eye_2d(), ray.direction_2d(), walls[i].a, walls[i].b);
    if (!hit || hit->t <= near || hit->t >= wall_depth) {
      continue;
    }
    wall_depth = hit->t;
    const double z = ray.z_at(hit->t);
    if (hit->t < nearest && z >= 0.0 && z <= wall_height) {
      nearest = hit->t;
      result = {shading_.wall_grey(walls[i], hit->s, z), kWall + static_cast<int>(i)};
    }
  }

  // Obstacles: prisms from the floor to their height, clipped by the near plane (the clipped part shows the
  // side the ray entered through).
  double obstacle_depth = kInfinity;
  const auto& obstacles = shading_.obstacles();
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const auto& obstacle = obstacles[i];
    const auto footprint = sim::intersect_ray_obstacle(ray.eye_2d(), ray.direction_2d(), obstacle.shape);
    if (!footprint) {
      continue;
    }
    // The depths where the ray is between the floor and the obstacle's top.
    double below_top_from = -kInfinity;
    double below_top_to = kInfinity;
    if (dz != 0.0) {
      const double at_floor = -ray.eye.z() / dz;
      const double at_top = (obstacle.height - ray.eye.z()) / dz;
      below_top_from = std::min(at_floor, at_top);
      below_top_to = std::max(at_floor, at_top);
    } else if (ray.eye.z() > obstacle.height) {
      continue;
    }
    const double side_enter = std::max(footprint->t_enter, near);
    const double enter = std::max(side_enter, below_top_from);
    const double exit = std::min(footprint->t_exit, below_top_to);
    if (enter > exit || enter >= obstacle_depth || enter >= wall_depth) {
      continue;
    }
    obstacle_depth = enter;
    nearest = enter;
    if (below_top_from > side_enter) {
      result = {sim::SceneShading::obstacle_top_grey(obstacle), kObstacleTop + static_cast<int>(i)};
    } else {
      const Eigen::Vector2d point = ray.eye_2d() + enter * ray.direction_2d();
      result = {shading_.obstacle_side_grey(obstacle, point, footprint->enter_normal, ray.z_at(enter)),
                kObstacleSide + static_cast<int>(i)};
    }
  }

  // Posters, in the world's order, over the wall they hang on (within 1 mm of its depth) unless an obstacle
  // hides them. Mip level from the ray differentials: the texture coordinates of the next pixel's ray along
  // the row and along the column.
  const auto& posters = shading_.posters();
  for (std::size_t i = 0; i < posters.size(); ++i) {
    const auto& poster = posters[i];
    if (poster.normal.dot(ray.eye_2d() - poster.left) <= 0.0) {
      continue;  // seen from behind
    }
    const auto point = poster_point(poster, ray);
    if (!point || point->depth <= near || point->depth > wall_depth * (1.0 + 1e-9) + 1e-3 ||
        point->depth >= obstacle_depth || point->s < 0.0 || point->s > 1.0 || point->t < 0.0 || point->t > 1.0) {
      continue;
    }
    const auto next_in_row = poster_point(poster, pixel_ray(pose, camera_, u + 1.0, v));
    const auto next_in_column = poster_point(poster, pixel_ray(pose, camera_, u, v + 1.0));
    const double level = sim::SceneShading::poster_mip_level(poster, next_in_row ? next_in_row->s - point->s : 0.0,
                                                             next_in_column ? next_in_column->t - point->t : 0.0);
    result = {sim::SceneShading::poster_grey(poster, point->s, point->t, level), kPoster + static_cast<int>(i)};
  }
  return result;
}

}  // namespace vsnav::testutil
