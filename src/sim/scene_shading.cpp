#include "vsnav/sim/scene_shading.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>

#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/pose2.hpp"
#include "vsnav/sim/procedural_texture.hpp"
#include "vsnav/sim/scenario.hpp"

namespace vsnav::sim {

namespace {

constexpr double kWallTexel = 0.01;       // [m] finest wall texel; coarser for very long walls
constexpr int kMaxStripTexels = 1 << 16;  // texels along all walls together
constexpr double kWallMean = 175.0;       // [grey] plaster
constexpr double kWallAmplitude = 22.0;   // [grey]
constexpr double kFloorMean = 105.0;      // [grey]
constexpr double kFloorAmplitude = 30.0;  // [grey]
constexpr double kCeilingGrey = 215.0;    // [grey]
// Direction of the light on the floor plane: walls and box sides facing it are brighter.
const Eigen::Vector2d kLight = Eigen::Vector2d(0.6, 0.8);

float side_shade(const Eigen::Vector2d& normal, double ambient) {
  return static_cast<float>(ambient + (1.0 - ambient) * std::abs(normal.normalized().dot(kLight)));
}

// Bilinear sample of a CV_32F level (at least 2 × 2) at texture coordinates (s, t) ∈ [0, 1]², pixel-centre
// convention, clamped to the border.
double sample_level(const cv::Mat& level, double s, double t) {
  const double x = std::clamp(s * level.cols - 0.5, 0.0, level.cols - 1.0);
  const double y = std::clamp(t * level.rows - 0.5, 0.0, level.rows - 1.0);
  const int x0 = std::min(static_cast<int>(x), level.cols - 2);
  const int y0 = std::min(static_cast<int>(y), level.rows - 2);
  const double fx = x - x0;
  const double fy = y - y0;
  const float* row0 = level.ptr<float>(y0) + x0;
  const float* row1 = level.ptr<float>(y0 + 1) + x0;
  const double top = row0[0] + fx * (row0[1] - row0[0]);
  const double bottom = row1[0] + fx * (row1[1] - row1[0]);
  return top + fy * (bottom - top);
}

}  // namespace

SceneShading::SceneShading(const World& world, const SceneAppearance& appearance)
    : wall_height_(world.wall_height) {
  if (!(appearance.texture_contrast >= 0.0) || !(appearance.near_plane > 0.0)) {
    throw InputError("camera renderer: texture_contrast must be ≥ 0 and near_plane > 0 m");
  }
  if (!(world.wall_height > 0.0)) {
    throw InputError("camera renderer: wall_height must be > 0 m");
  }

  // The walls share one strip of wall texture, box faces and cylinder sides another, each surface on its own
  // stretch of its strip so that no two look alike. Two strips: adding an obstacle leaves the walls unchanged.
  double wall_length = 0.0;
  for (const WallSegment& segment : world.wall_segments()) {
    wall_length += (segment.b - segment.a).norm();
  }
  texel_ = std::max(kWallTexel, wall_length / kMaxStripTexels);

  double offset = 0.0;
  for (const WallSegment& segment : world.wall_segments()) {
    const Eigen::Vector2d along = segment.b - segment.a;
    const double length = along.norm();
    walls_.push_back({segment.a, segment.b, offset / texel_, length, side_shade({-along.y(), along.x()}, 0.7)});
    offset += length;
  }
  const double contrast = appearance.texture_contrast;
  const int height_texels = std::max(2, static_cast<int>(std::ceil(world.wall_height / texel_)) + 2);
  // Finest features 4 cm: finer ones would alias on distant walls, which have no mip-map.
  const int finest_cell = std::max(1, static_cast<int>(std::lround(0.04 / texel_)));
  const auto strip = [&](double length, std::uint64_t seed) {
    return make_value_noise(seed, std::max(2, static_cast<int>(std::ceil(length / texel_)) + 2), height_texels,
                            finest_cell, kWallMean, kWallAmplitude * contrast);
  };
  wall_strip_ = strip(offset, world.texture_seed);

  // The obstacles' sides, then the people's on a stretch of their own below them: the obstacles look the same
  // with people or without (a reference image is rendered without them).
  std::mt19937_64 albedo_rng(world.texture_seed ^ 0x0b5fac1e5ULL);
  const auto add_surfaces = [&](const std::vector<Obstacle>& shapes, double first_row) {
    double length = 0.0;
    for (const Obstacle& obstacle : shapes) {
      const float albedo = static_cast<float>(std::uniform_real_distribution<double>(0.55, 0.85)(albedo_rng));
      obstacles_.push_back({obstacle, obstacle_height(obstacle), albedo, first_row + length / texel_});
      if (const auto* box = std::get_if<BoxObstacle>(&obstacle)) {
        length += 2.0 * (box->size.x() + box->size.y());
      } else {
        length += 2.0 * geometry::pi * std::get<CylinderObstacle>(obstacle).radius;
      }
    }
    return length;
  };
  obstacle_strip_ = strip(add_surfaces(world.obstacles, 0.0), world.texture_seed + 2);
  first_person_ = obstacles_.size();
  if (!world.people.empty()) {
    const std::vector<CylinderObstacle> people = world.people_at(0.0);
    const double people_length =
        add_surfaces(std::vector<Obstacle>(people.begin(), people.end()), obstacle_strip_.rows);
    cv::vconcat(obstacle_strip_, strip(people_length, world.texture_seed + 3), obstacle_strip_);
  }
  floor_tile_ = make_value_noise(world.texture_seed + 1, kFloorTile, kFloorTile, 4, kFloorMean,
                                 kFloorAmplitude * contrast);

  for (const Poster& poster : world.posters) {
    const cv::Mat texture = poster_texture(poster);  // generated here for a procedural:SEED poster
    if (texture.type() != CV_8UC1 || texture.cols < 2 || texture.rows < 2) {
      throw InputError("camera renderer: poster '" + poster.id + "' needs an 8-bit grey texture of at least 2 x 2 px");
    }
    const auto corners = poster.corners();
    PosterSurface surface;
    surface.left = corners[3].head<2>();
    surface.right = corners[2].head<2>();
    surface.normal = poster.normal();
    surface.bottom = corners[3].z();
    surface.top = corners[0].z();
    cv::Mat base;
    texture.convertTo(base, CV_32F);
    surface.mip.push_back(base);
    // Each level by area averaging from the base: its texels tile the poster exactly (also for odd sizes, where
    // a pyramid of halvings would shift), so texture coordinates mean the same point on every level.
    for (int factor = 2; base.cols / factor >= 2 && base.rows / factor >= 2; factor *= 2) {
      cv::Mat level;
      cv::resize(base, level, cv::Size(base.cols / factor, base.rows / factor), 0, 0, cv::INTER_AREA);
      surface.mip.push_back(level);
    }
    posters_.push_back(std::move(surface));
  }
}

double SceneShading::wall_grey(const WallSurface& wall, double s, double z) const {
  const double position =
      std::clamp(wall.texture_offset + s * wall.length / texel_, 0.0, wall_strip_.rows - 1.001);
  const int row = static_cast<int>(position);
  const double row_weight = position - row;
  const double texel = std::clamp((wall_height_ - z) / texel_, 0.0, wall_strip_.cols - 2.0);
  const int column = static_cast<int>(texel);
  const double column_weight = texel - column;
  const std::uint8_t* strip0 = wall_strip_.ptr<std::uint8_t>(row);
  const std::uint8_t* strip1 = wall_strip_.ptr<std::uint8_t>(std::min(row + 1, wall_strip_.rows - 1));
  const double a = strip0[column] + column_weight * (strip0[column + 1] - strip0[column]);
  const double b = strip1[column] + column_weight * (strip1[column + 1] - strip1[column]);
  return wall.shade * (a + row_weight * (b - a));
}

double SceneShading::ceiling_grey(double depth) { return kCeilingGrey * (0.8 + 0.2 * std::exp(-depth / 4.0)); }

SceneShading::FloorShade SceneShading::floor_shade(double depth) {
  // Far floor fades to its mean: there one pixel covers many texels and the texture would alias.
  const double detail = std::clamp(1.0 - depth / kFloorDetailDepth, 0.0, 1.0);
  const double shade = 0.6 + 0.4 * std::exp(-depth / 6.0);
  return {static_cast<float>(shade * detail), static_cast<float>(shade * kFloorMean * (1.0 - detail))};
}

double SceneShading::floor_grey(const Eigen::Vector2d& point, double depth) const {
  const FloorShade shade = floor_shade(depth);
  if (shade.gain == 0.0f) {
    return shade.offset;
  }
  const double texel_x = point.x() / kFloorTexel;
  const double texel_y = point.y() / kFloorTexel;
  const double floor_x = std::floor(texel_x);
  const double floor_y = std::floor(texel_y);
  // The tile is periodic: texel indices modulo its size, made non-negative.
  const auto wrap = [](double index) {
    const int wrapped = static_cast<int>(std::fmod(index, static_cast<double>(kFloorTile)));
    return wrapped < 0 ? wrapped + kFloorTile : wrapped;
  };
  const int x0 = wrap(floor_x);
  const int y0 = wrap(floor_y);
  const int x1 = (x0 + 1) % kFloorTile;
  const int y1 = (y0 + 1) % kFloorTile;
  const double ax = texel_x - floor_x;
  const double ay = texel_y - floor_y;
  const std::uint8_t* r0 = floor_tile_.ptr<std::uint8_t>(y0);
  const std::uint8_t* r1 = floor_tile_.ptr<std::uint8_t>(y1);
  const double top = r0[x0] + ax * (r0[x1] - r0[x0]);
  const double bottom = r1[x0] + ax * (r1[x1] - r1[x0]);
  return shade.offset + shade.gain * (top + ay * (bottom - top));
}

double SceneShading::horizon_grey() { return 0.6 * kFloorMean; }

float SceneShading::obstacle_side_shade(const ObstacleSurface& obstacle, const Eigen::Vector2d& outward_normal) {
  return obstacle.albedo * side_shade(outward_normal, 0.55);
}

double SceneShading::obstacle_side_position(const ObstacleSurface& obstacle, const Eigen::Vector2d& point) {
  if (const auto* box = std::get_if<BoxObstacle>(&obstacle.shape)) {
    const Eigen::Vector2d local = geometry::Pose2{box->center.x(), box->center.y(), box->yaw}.inverse() * point;
    return local.x() + local.y() + 0.5 * (box->size.x() + box->size.y());
  }
  const auto& cylinder = std::get<CylinderObstacle>(obstacle.shape);
  const Eigen::Vector2d radial = point - cylinder.center;
  return cylinder.radius * (std::atan2(radial.y(), radial.x()) + geometry::pi);
}

double SceneShading::obstacle_side_grey(const ObstacleSurface& obstacle, const Eigen::Vector2d& point,
                                        const Eigen::Vector2d& outward_normal, double z) const {
  const int row = std::clamp(static_cast<int>(obstacle.texture_offset + obstacle_side_position(obstacle, point) / texel_),
                             0, obstacle_strip_.rows - 1);
  const int column = std::clamp(static_cast<int>((wall_height_ - z) / texel_), 0, obstacle_strip_.cols - 1);
  return obstacle_side_shade(obstacle, outward_normal) * obstacle_strip_.ptr<std::uint8_t>(row)[column];
}

double SceneShading::obstacle_top_grey(const ObstacleSurface& obstacle) { return obstacle.albedo * 0.95 * kWallMean; }

double SceneShading::poster_mip_level(const PosterSurface& poster, double s_per_pixel, double t_per_pixel) {
  const cv::Mat& base = poster.mip.front();
  const double rate = std::max(std::abs(s_per_pixel) * base.cols, std::abs(t_per_pixel) * base.rows);
  return std::clamp(std::log2(std::max(rate, 1.0)), 0.0, poster.mip.size() - 1.0);
}

double SceneShading::poster_grey(const PosterSurface& poster, double s, double t, double level) {
  const int level0 = static_cast<int>(level);
  const int level1 = std::min(level0 + 1, static_cast<int>(poster.mip.size()) - 1);
  const double weight = level - level0;
  const double g0 = sample_level(poster.mip[level0], s, t);
  return weight == 0.0 ? g0 : g0 + weight * (sample_level(poster.mip[level1], s, t) - g0);
}

void SceneShading::place_people(const std::vector<CylinderObstacle>& people) {
  if (people.size() != obstacles_.size() - first_person_) {
    throw InputError("camera renderer: " + std::to_string(people.size()) + " people placed in a world of " +
                     std::to_string(obstacles_.size() - first_person_));
  }
  for (std::size_t i = 0; i < people.size(); ++i) {
    obstacles_[first_person_ + i].shape = people[i];
  }
}

}  // namespace vsnav::sim
