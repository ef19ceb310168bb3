#include "vsnav/sim/camera_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/polyline.hpp"
#include "vsnav/geometry/se3.hpp"
#include "vsnav/sim/pixel_noise.hpp"
#include "vsnav/sim/ray_intersection.hpp"

namespace vsnav::sim {

namespace {

constexpr double kUnbounded = std::numeric_limits<double>::infinity();  // a depth or a column with no limit
constexpr int kFloorTile = SceneShading::kFloorTile;
constexpr double kFloorTexel = SceneShading::kFloorTexel;
// [texel] whole tiles added to floor texel coordinates to keep them positive: the floor is textured up to
// 12 m deep, ≤ 11.5 × 12 m / kFloorTexel = 6900 texels from the camera along a ray of a 170° camera. The
// coordinates then stay below 2^14, where a float resolves 1/1000 texel.
constexpr double kFloorTileShift = 8.0 * kFloorTile;

// Rounded and saturated. min/max rather than std::clamp: they compile to single instructions, std::clamp to
// jumps that the inner loops mispredict.
std::uint8_t to_grey(double value) {
  return static_cast<std::uint8_t>(std::min(std::max(value + 0.5, 0.0), 255.0));
}

// to_grey of `count` floats: branch-free float arithmetic, vectorized by the compiler. Equal to to_grey
// except that a value within a float ulp of k + ½ may round to the other side (values < 256: ulp ≤ 3e-5).
void round_to_grey(const float* values, std::uint8_t* greys, int count) {
  for (int i = 0; i < count; ++i) {
    greys[i] = static_cast<std::uint8_t>(static_cast<int>(std::min(std::max(values[i] + 0.5f, 0.0f), 255.0f)));
  }
}

// One column of a CV_32F poster level (at least 2 × 2) at texture abscissa s ∈ [0, 1], sampled at the rows of an
// image column whose texture ordinate is linear in the row, t(v) = t_at_row0 + v · t_per_row: bilinear,
// pixel-centre convention, clamped to the border. The horizontal weights are computed once for the column; the
// vertical position is float arithmetic without branches (level rows < 2^13: float keeps 1e-3 texel).
class PosterColumn {
 public:
  PosterColumn(const cv::Mat& level, double s, double t_at_row0, double t_per_row)
      : level_(level),
        y_at_row0_(static_cast<float>(t_at_row0 * level.rows - 0.5)),
        y_per_row_(static_cast<float>(t_per_row * level.rows)),
        y_last_(static_cast<float>(level.rows - 1)),
        row_last_(level.rows - 2) {
    const double x = std::clamp(s * level.cols - 0.5, 0.0, level.cols - 1.0);
    x0_ = std::min(static_cast<int>(x), level.cols - 2);
    fx_ = static_cast<float>(x - x0_);
  }
  float sample(int v) const {
    const float y = std::min(std::max(y_at_row0_ + static_cast<float>(v) * y_per_row_, 0.0f), y_last_);
    const int y0 = std::min(static_cast<int>(y), row_last_);
    const float fy = y - static_cast<float>(y0);
    const float* row0 = level_.ptr<float>(y0) + x0_;
    const float* row1 = level_.ptr<float>(y0 + 1) + x0_;
    const float top = row0[0] + fx_ * (row0[1] - row0[0]);
    const float bottom = row1[0] + fx_ * (row1[1] - row1[0]);
    return top + fy * (bottom - top);
  }

 private:
  const cv::Mat& level_;
  float y_at_row0_;  // [level texel] sample ordinate at row 0, pixel-centre convention
  float y_per_row_;  // [level texel / px]
  float y_last_;
  int row_last_;
  int x0_ = 0;
  float fx_ = 0.0f;
};

}  // namespace

void CameraConfig::validate() const {
  const auto require = [](bool condition, const std::string& message) {
    if (!condition) {
      throw InputError("camera configuration: " + message);
    }
  };
  require(width >= 16 && width <= 8192 && height >= 16 && height <= 8192, "image size must be in [16, 8192] px");
  require(hfov > 0.0 && hfov < geometry::deg_to_rad(170.0), "hfov must be in (0, 170) degrees");
  require(rate_hz > 0.0 && std::isfinite(rate_hz), "rate_hz must be > 0");
  require(std::isfinite(mount.x) && std::isfinite(mount.y) && mount.z > 0.0 && std::isfinite(mount.z),
          "mount must be finite with z > 0");
  require(noise_sigma >= 0.0 && std::isfinite(noise_sigma), "noise_sigma must be ≥ 0");
  require(shutter_time >= 0.0 && shutter_time <= 1.0, "shutter_time must be in [0, 1] s");
  require(exposure > 0.0 && exposure <= 4.0, "exposure must be in (0, 4]");
  require(exposure_jitter >= 0.0 && exposure_jitter <= 0.5, "exposure_jitter must be in [0, 0.5]");
}

geometry::PinholeCamera CameraConfig::pinhole() const {
  return geometry::PinholeCamera::from_horizontal_fov(width, height, hfov);
}

Eigen::Isometry3d LevelCameraPose::world_T_optical() const {
  return geometry::make_isometry(geometry::rotation_z(world_T_camera.theta) * geometry::robot_R_optical(),
                                 Eigen::Vector3d(world_T_camera.x, world_T_camera.y, height));
}

LevelCameraPose camera_pose_on_robot(const geometry::Pose2& world_T_robot, const SensorMount& mount, double right) {
  return {world_T_robot * geometry::Pose2{mount.x, mount.y - right, 0.0}, mount.z};
}

// Per-row values of a frame: the floor's depth [m] and shading (grey = offset + gain · texture), and the
// ceiling's grey. The floor's depth falls with the row below the horizon, so its rows are in three runs: the
// horizon of an open world (depth 0 stands for infinity), rows beyond the detail depth (gain 0: the mean
// alone) and, from floor_textured_first on, textured rows.
struct CameraRenderer::RowTables {
  std::vector<float> floor_depth;
  std::vector<float> floor_gain;
  std::vector<float> floor_offset;
  std::vector<std::uint8_t> ceiling_grey;
  int floor_textured_first = 0;  // [px] the first row whose floor is textured (gain > 0); all below it are
};

// What a column needs besides its ray, allocated once per frame: the rows already painted and the obstacles
// along the ray.
struct CameraRenderer::Candidate {
  const SceneShading::ObstacleSurface* surface;
  RayInterval interval;
};
struct CameraRenderer::ColumnScratch {
  std::vector<std::uint8_t> painted;
  std::vector<Candidate> candidates;
  std::vector<float> greys;  // [grey] a run of rows shaded before rounding, so that the rounding vectorizes
  std::vector<float> wall_texels;  // [grey] the column of the wall strip at the hit, shaded, one per texel of height
};

// One image column: its ray on the floor plan, origin at the optical centre, scaled so that the ray
// parameter is the depth Z along the optical axis.
struct CameraRenderer::ColumnRay {
  Eigen::Vector2d origin;     // [m] optical centre
  Eigen::Vector2d direction;  // forward + x_n · right
  Eigen::Vector2d forward;    // unit optical axis
  Eigen::Vector2d right;      // unit image x axis
  double u;                   // [px] column centre
};

CameraRenderer::CameraRenderer(const World& world, const geometry::PinholeCamera& camera,
                               const SceneAppearance& appearance)
    : camera_(camera), appearance_(appearance), shading_(world, appearance) {
  if (camera.intrinsics().skew != 0.0) {
    throw InputError("camera renderer: the camera must have zero skew (got " +
                     std::to_string(camera.intrinsics().skew) + " px)");
  }
}

cv::Mat CameraRenderer::render(const LevelCameraPose& pose) const {
  cv::Mat image;
  render(pose, image);
  return image;
}

void CameraRenderer::render(const LevelCameraPose& pose, cv::Mat& image) const {
  const double wall_height = shading_.wall_height();
  if (!(pose.height > 0.0 && pose.height < wall_height)) {
    throw InputError("camera renderer: the camera height must be in (0, wall_height = " +
                     std::to_string(wall_height) + ") m (got " + std::to_string(pose.height) + ")");
  }
  const int width = camera_.width();
  const int height = camera_.height();
  const auto& k = camera_.intrinsics();

  // Floor and ceiling depend on the row only (a level camera): their depth and shading, once per frame.
  RowTables tables;
  tables.floor_depth.resize(height);
  tables.floor_gain.resize(height);
  tables.floor_offset.resize(height);
  tables.ceiling_grey.resize(height);
  for (int v = 0; v < height; ++v) {
    const double below = v - k.vc;
    const double ceiling_depth = below < 0.0 ? k.fv * (wall_height - pose.height) / -below : kUnbounded;
    tables.ceiling_grey[v] = to_grey(SceneShading::ceiling_grey(ceiling_depth));
    const double depth = below > 0.0 ? k.fv * pose.height / below : 0.0;
    const SceneShading::FloorShade shade = SceneShading::floor_shade(depth);
    tables.floor_depth[v] = static_cast<float>(depth);
    tables.floor_gain[v] = shade.gain;
    tables.floor_offset[v] = shade.offset;
  }
  tables.floor_textured_first = height;
  while (tables.floor_textured_first > 0 && tables.floor_gain[tables.floor_textured_first - 1] > 0.0f) {
    --tables.floor_textured_first;
  }

  // Rendered column by column into a transposed buffer (each column contiguous), transposed at the end. The
  // buffers live as long as the thread: a simulation renders hundreds of frames of one size.
  thread_local cv::Mat columns;
  thread_local ColumnScratch scratch;
  columns.create(width, height, CV_8U);
  scratch.painted.resize(height);
  scratch.greys.resize(height);
  scratch.wall_texels.resize(static_cast<std::size_t>(shading_.wall_strip().cols));
  const double heading = pose.world_T_camera.theta;
  const Eigen::Vector2d forward(std::cos(heading), std::sin(heading));
  const Eigen::Vector2d right(std::sin(heading), -std::cos(heading));
  const Eigen::Vector2d origin = pose.world_T_camera.translation();
  for (int u = 0; u < width; ++u) {
    const double xn = (u - k.uc) / k.fu;
    const ColumnRay ray{origin, forward + xn * right, forward, right, static_cast<double>(u)};
    render_column(pose, ray, tables, scratch, columns.ptr<std::uint8_t>(u));
  }
  cv::transpose(columns, image);
}

void CameraRenderer::render_column(const LevelCameraPose& pose, const ColumnRay& ray, const RowTables& tables,
                                   ColumnScratch& scratch, std::uint8_t* out) const {
  std::uint8_t* painted = scratch.painted.data();
  const int rows = camera_.height();
  const auto& k = camera_.intrinsics();
  const double camera_height = pose.height;
  const double near = appearance_.near_plane;
  const double wall_height = shading_.wall_height();
  const double texel_size = shading_.texel();  // [m]
  const cv::Mat& wall_strip = shading_.wall_strip();
  const cv::Mat& obstacle_strip = shading_.obstacle_strip();
  const cv::Mat& floor_tile = shading_.floor_tile();
  // Image row of the point at depth z_depth and height z [m]: v = v_c + f_v (h − z) / Z.
  const auto row_at = [&](double depth, double z) { return k.vc + k.fv * (camera_height - z) / depth; };
  const auto first_row = [&](double v) { return std::max(0, static_cast<int>(std::ceil(v))); };
  const auto last_row = [&](double v) { return std::min(rows - 1, static_cast<int>(std::floor(v))); };

  // The nearest wall along the column's ray.
  double wall_depth = kUnbounded;
  const SceneShading::WallSurface* wall = nullptr;
  double wall_s = 0.0;
  for (const SceneShading::WallSurface& candidate : shading_.walls()) {
    const auto hit = intersect_ray_segment(ray.origin, ray.direction, candidate.a, candidate.b);
    if (hit && hit->t > near && hit->t < wall_depth) {
      wall_depth = hit->t;
      wall = &candidate;
      wall_s = hit->s;
    }
  }

  // Obstacles nearer than the wall, drawn front to back: each paints only rows nothing nearer has painted.
  std::vector<Candidate>& nearest = scratch.candidates;
  nearest.clear();
  for (const SceneShading::ObstacleSurface& surface : shading_.obstacles()) {
    const auto interval = intersect_ray_obstacle(ray.origin, ray.direction, surface.shape);
    if (interval && interval->t_exit > near && interval->t_enter < wall_depth) {
      nearest.push_back({&surface, *interval});
    }
  }
  // Most columns see no obstacle: then nothing is painted and the fills below need no per-row test.
  const bool occluded = !nearest.empty();
  if (occluded) {
    std::memset(painted, 0, static_cast<std::size_t>(rows));
  }
  std::sort(nearest.begin(), nearest.end(),
            [](const Candidate& a, const Candidate& b) { return a.interval.t_enter < b.interval.t_enter; });
  for (const Candidate& candidate : nearest) {
    const SceneShading::ObstacleSurface& surface = *candidate.surface;
    const double enter = std::max(candidate.interval.t_enter, near);
    const double exit = candidate.interval.t_exit;
    const double top = surface.height;
    // The side facing the camera: texture from the strip, shaded by its orientation.
    const Eigen::Vector2d hit = ray.origin + enter * ray.direction;
    const double along = SceneShading::obstacle_side_position(surface, hit);
    const float shade = SceneShading::obstacle_side_shade(surface, candidate.interval.enter_normal);
    const std::uint8_t* strip = obstacle_strip.ptr<std::uint8_t>(
        std::clamp(static_cast<int>(surface.texture_offset + along / texel_size), 0, obstacle_strip.rows - 1));
    const int v_first = first_row(row_at(enter, top));
    const int v_last = last_row(row_at(enter, 0.0));
    for (int v = v_first; v <= v_last; ++v) {
      if (painted[v] == 0) {
        const double z = camera_height - (v - k.vc) * enter / k.fv;
        const int texel = std::clamp(static_cast<int>((wall_height - z) / texel_size), 0, obstacle_strip.cols - 1);
        out[v] = to_grey(shade * strip[texel]);
        painted[v] = 1;
      }
    }
    // The top, seen from above: lit from the ceiling, brighter than the sides.
    if (camera_height > top) {
      const std::uint8_t top_grey = to_grey(SceneShading::obstacle_top_grey(surface));
      for (int v = first_row(row_at(exit, top)); v < v_first && v < rows; ++v) {
        if (painted[v] == 0) {
          out[v] = top_grey;
          painted[v] = 1;
        }
      }
    }
  }
  const auto is_free = [&](int v) { return !occluded || painted[v] == 0; };
  // Rows [first, last] shaded by grey(v): first into floats, then rounded in a loop of its own, which the
  // compiler vectorizes (the shading's texture lookups do not).
  float* greys = scratch.greys.data();
  const auto fill_rows = [&](int first, int last, const auto& grey) {
    for (int v = first; v <= last; ++v) {
      greys[v] = grey(v);
    }
    if (occluded) {
      for (int v = first; v <= last; ++v) {
        if (painted[v] == 0) {
          out[v] = to_grey(greys[v]);
        }
      }
    } else {
      round_to_grey(greys + first, out + first, last - first + 1);
    }
  };

  // Ceiling above the wall, floor below it; both shaded by their depth, which depends on the row only.
  const double wall_top = std::isfinite(wall_depth) ? row_at(wall_depth, wall_height) : k.vc;
  const double wall_bottom = std::isfinite(wall_depth) ? row_at(wall_depth, 0.0) : k.vc;
  const int ceiling_last = std::min(rows - 1, static_cast<int>(std::ceil(wall_top)) - 1);
  if (!occluded && ceiling_last >= 0) {
    std::memcpy(out, tables.ceiling_grey.data(), static_cast<std::size_t>(ceiling_last + 1));
  } else {
    for (int v = 0; v <= ceiling_last; ++v) {
      if (painted[v] == 0) {
        out[v] = tables.ceiling_grey[v];
      }
    }
  }
  // Floor texel coordinates, shifted by whole tiles (the tile is periodic) so that they stay positive where
  // the texture is drawn (depth < SceneShading::kFloorDetailDepth): truncation is then the floor, without a
  // call per pixel. In float: see kFloorTileShift.
  const auto step_x = static_cast<float>(ray.direction.x() / kFloorTexel);
  const auto step_y = static_cast<float>(ray.direction.y() / kFloorTexel);
  const auto origin_x = static_cast<float>(std::fmod(ray.origin.x() / kFloorTexel, kFloorTile) + kFloorTileShift);
  const auto origin_y = static_cast<float>(std::fmod(ray.origin.y() / kFloorTexel, kFloorTile) + kFloorTileShift);
  const float* floor_depth = tables.floor_depth.data();
  const float* floor_gain = tables.floor_gain.data();
  const float* floor_offset = tables.floor_offset.data();
  const std::uint8_t* tile = floor_tile.ptr<std::uint8_t>();
  const auto tile_stride = static_cast<std::ptrdiff_t>(floor_tile.step[0]);
  // A textured row (floor_gain[v] > 0): bilinear in the tile.
  const auto textured_floor_grey = [&](int v) {
    const float depth = floor_depth[v];
    const float texel_x = origin_x + depth * step_x;
    const float texel_y = origin_y + depth * step_y;
    const int ix = static_cast<int>(texel_x);
    const int iy = static_cast<int>(texel_y);
    const int x0 = ix & (kFloorTile - 1);
    const int x1 = (x0 + 1) & (kFloorTile - 1);
    const float ax = texel_x - static_cast<float>(ix);
    const float ay = texel_y - static_cast<float>(iy);
    const std::uint8_t* r0 = tile + (iy & (kFloorTile - 1)) * tile_stride;
    const std::uint8_t* r1 = tile + ((iy + 1) & (kFloorTile - 1)) * tile_stride;
    const float top = r0[x0] + ax * (r0[x1] - r0[x0]);
    const float sample = top + ay * (r1[x0] + ax * (r1[x1] - r1[x0]) - top);
    return floor_offset[v] + floor_gain[v] * sample;
  };
  // Any row below the horizon.
  const auto floor_grey = [&](int v) {
    if (!(floor_depth[v] > 0.0f)) {
      return static_cast<float>(SceneShading::horizon_grey());  // the horizon of an open world: the floor infinitely far
    }
    return floor_gain[v] == 0.0f ? floor_offset[v] : textured_floor_grey(v);  // beyond the detail depth: the mean alone
  };
  const int floor_first = std::max(0, static_cast<int>(std::floor(wall_bottom)) + 1);
  const int textured_first = std::max(floor_first, tables.floor_textured_first);
  fill_rows(floor_first, textured_first - 1, floor_grey);
  fill_rows(textured_first, rows - 1, textured_floor_grey);

  if (wall == nullptr) {
    return;
  }
  // The wall: one column of the strip, bilinear between the two strip rows around the hit.
  const double strip_position = std::clamp(wall->texture_offset + wall_s * wall->length / texel_size, 0.0,
                                           wall_strip.rows - 1.001);
  const int strip_row = static_cast<int>(strip_position);
  const float strip_weight = static_cast<float>(strip_position - strip_row);
  const std::uint8_t* strip0 = wall_strip.ptr<std::uint8_t>(strip_row);
  const std::uint8_t* strip1 = wall_strip.ptr<std::uint8_t>(std::min(strip_row + 1, wall_strip.rows - 1));
  const int wall_first = first_row(wall_top);
  const int wall_last = last_row(wall_bottom);
  // Texel along the height as a linear function of the row: (H − z(v)) / texel, in float (a few thousand texels
  // at most: float keeps 1e-3 texel, hundredths of a grey level) and clamped without branches.
  const auto texel_at_row0 = static_cast<float>((wall_height - camera_height - k.vc * wall_depth / k.fv) / texel_size);
  const auto texel_per_row = static_cast<float>(wall_depth / (k.fv * texel_size));
  const auto texel_last = static_cast<float>(wall_strip.cols - 2);
  const auto texel_at = [&](int v) {
    return std::min(std::max(texel_at_row0 + static_cast<float>(v) * texel_per_row, 0.0f), texel_last);
  };
  // The bilinear lookup is separable: the two strip rows are blended (and shaded) once for the texels the
  // column's rows reach, in a loop the compiler vectorizes; each row then interpolates that one column.
  const int wall_rows_first = std::clamp(std::min(wall_first, static_cast<int>(std::lround(wall_top))), 0, rows - 1);
  const int wall_rows_last = std::clamp(std::max(wall_last, static_cast<int>(std::lround(wall_bottom))), 0, rows - 1);
  const int blend_first = static_cast<int>(texel_at(wall_rows_first));
  const int blend_last = static_cast<int>(texel_at(wall_rows_last)) + 1;
  float* blended = scratch.wall_texels.data();
  const float shade = wall->shade;
  for (int i = blend_first; i <= blend_last; ++i) {
    blended[i] = shade * (strip0[i] + strip_weight * (strip1[i] - strip0[i]));
  }
  const auto wall_grey = [&](int v) {
    const float texel = texel_at(v);
    const int i = static_cast<int>(texel);
    const float f = texel - static_cast<float>(i);
    return blended[i] + f * (blended[i + 1] - blended[i]);
  };
  fill_rows(wall_first, wall_last, wall_grey);
  // The rows that hold the wall's top and bottom edges: blended by the fraction of the pixel the wall covers,
  // so that the lines where walls meet floor and ceiling are not staircases.
  const int bottom_row = static_cast<int>(std::lround(wall_bottom));
  if (bottom_row >= 0 && bottom_row < rows && is_free(bottom_row)) {
    const double coverage = std::clamp(wall_bottom - (bottom_row - 0.5), 0.0, 1.0);
    out[bottom_row] = to_grey(coverage * wall_grey(bottom_row) + (1.0 - coverage) * floor_grey(bottom_row));
  }
  const int top_row = static_cast<int>(std::lround(wall_top));
  if (top_row >= 0 && top_row < rows && is_free(top_row)) {
    const double coverage = std::clamp((top_row + 0.5) - wall_top, 0.0, 1.0);
    out[top_row] = to_grey(coverage * wall_grey(top_row) + (1.0 - coverage) * tables.ceiling_grey[top_row]);
  }

  // Posters on the visible wall, blended over it by the fraction of each pixel they cover.
  for (const SceneShading::PosterSurface& poster : shading_.posters()) {
    if (poster.normal.dot(ray.origin - poster.left) <= 0.0) {
      continue;  // seen from behind
    }
    const std::optional<SegmentHit> crossing = intersect_lines(ray.origin, ray.direction, poster.left, poster.right);
    if (!crossing || crossing->t <= near || crossing->t > wall_depth * (1.0 + 1e-9) + 1e-3) {
      continue;
    }
    const double depth = crossing->t;
    // Horizontal coverage from the image columns of its vertical edges (a level camera keeps them vertical).
    const auto edge_column = [&](const Eigen::Vector2d& end, double behind_value) {
      const Eigen::Vector2d offset = end - ray.origin;
      const double end_depth = offset.dot(ray.forward);
      return end_depth <= near ? behind_value : k.uc + k.fu * offset.dot(ray.right) / end_depth;
    };
    const double u_min = edge_column(poster.left, -kUnbounded);
    const double u_max = edge_column(poster.right, kUnbounded);
    const double coverage_u = std::clamp(std::min(ray.u + 0.5, u_max) - std::max(ray.u - 0.5, u_min), 0.0, 1.0);
    if (coverage_u <= 0.0) {
      continue;
    }
    const double s = std::clamp(crossing->s, 0.0, 1.0);
    // Mip level from the texels per pixel, the larger of the horizontal and the vertical rates.
    const std::optional<SegmentHit> next =
        intersect_lines(ray.origin, ray.direction + ray.right / k.fu, poster.left, poster.right);
    const double next_s = next ? next->s : 0.0;
    const double v_top = row_at(depth, poster.top);
    const double v_bottom = row_at(depth, poster.bottom);
    const cv::Mat& base = poster.mip.front();
    const double rate = std::max(std::abs(next_s - s) * base.cols, base.rows / (v_bottom - v_top));
    const double level = std::clamp(std::log2(std::max(rate, 1.0)), 0.0, poster.mip.size() - 1.0);
    const int level0 = static_cast<int>(level);
    const int level1 = std::min(level0 + 1, static_cast<int>(poster.mip.size()) - 1);
    const float level_weight = static_cast<float>(level - level0);
    // The column meets the poster at one texture abscissa s: the horizontal half of each bilinear lookup is
    // the same for every row, and the texture ordinate is linear in the row.
    const double t_per_row = depth / (k.fv * (poster.top - poster.bottom));
    const double t_at_row0 = (poster.top - camera_height - k.vc * depth / k.fv) / (poster.top - poster.bottom);
    const PosterColumn column0(poster.mip[level0], s, t_at_row0, t_per_row);
    const PosterColumn column1(poster.mip[level1], s, t_at_row0, t_per_row);
    const auto poster_grey = [&](int v) {
      const float g0 = column0.sample(v);
      return level_weight == 0.0f ? g0 : g0 + level_weight * (column1.sample(v) - g0);
    };
    const int v_first = std::max(0, static_cast<int>(std::ceil(v_top - 0.5)));
    const int v_last = std::min(rows - 1, static_cast<int>(std::floor(v_bottom + 0.5)));
    // Rows the poster covers entirely, in a column it covers entirely and nothing occludes, replace what the
    // wall drew: shaded and rounded in runs (fill_rows); only the rows of its edges are blended.
    int inner_first = 0;
    int inner_last = -1;
    if (coverage_u == 1.0 && !occluded) {
      inner_first = std::max(v_first, static_cast<int>(std::ceil(v_top + 0.5)));
      inner_last = std::min(v_last, static_cast<int>(std::floor(v_bottom - 0.5)));
    }
    if (inner_first <= inner_last) {
      fill_rows(inner_first, inner_last, poster_grey);
    } else {  // none: every row is blended
      inner_first = v_last + 1;
      inner_last = v_last;
    }
    const auto blend_row = [&](int v) {
      if (!is_free(v)) {
        return;
      }
      const double coverage = coverage_u * std::clamp(std::min(v + 0.5, v_bottom) - std::max(v - 0.5, v_top), 0.0, 1.0);
      if (coverage > 0.0) {
        out[v] = to_grey(out[v] + coverage * (poster_grey(v) - out[v]));
      }
    };
    for (int v = v_first; v < inner_first; ++v) {
      blend_row(v);
    }
    for (int v = inner_last + 1; v <= v_last; ++v) {
      blend_row(v);
    }
  }
}

void apply_camera_effects(cv::Mat& image, const CameraConfig& config, double turn_rate, std::mt19937_64& rng) {
  config.validate();
  if (image.type() != CV_8UC1) {
    throw InputError("apply_camera_effects: the image must be 8-bit grey");
  }
  const double blur_px = std::abs(turn_rate) * config.shutter_time * config.pinhole().intrinsics().fu;
  if (blur_px > 1.0) {
    // A box of length blur_px along the rows, its end taps weighted by the fraction they cover.
    const int half = static_cast<int>(std::ceil((blur_px - 1.0) / 2.0));
    cv::Mat kernel(1, 2 * half + 1, CV_32F);
    for (int tap = -half; tap <= half; ++tap) {
      kernel.at<float>(0, tap + half) = static_cast<float>(std::clamp(blur_px / 2.0 + 0.5 - std::abs(tap), 0.0, 1.0));
    }
    kernel /= cv::sum(kernel)[0];
    cv::filter2D(image, image, -1, kernel, cv::Point(-1, -1), 0.0, cv::BORDER_REPLICATE);
  }
  // Drawn for every frame, jitter or not, so that the pixel noise below does not depend on the jitter.
  const double gain = config.exposure * std::max(0.0, 1.0 + config.exposure_jitter *
                                                               std::normal_distribution<double>(0.0, 1.0)(rng));
  if (config.noise_sigma > 0.0) {
    scale_and_add_gaussian_noise(image, gain, config.noise_sigma, rng());
  } else if (gain != 1.0) {
    image.convertTo(image, CV_8U, gain);
  }
}

}  // namespace vsnav::sim
