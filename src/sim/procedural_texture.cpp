#include "vsnav/sim/procedural_texture.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>
#include <vector>

#include "random_draws.hpp"
#include "vsnav/error.hpp"

namespace vsnav::sim {

namespace {

using detail::Rng;
using detail::uniform;
using detail::uniform_int;

// One octave: a random grid of cell_px-sized cells, upsampled by bicubic interpolation, periodic.
cv::Mat noise_octave(Rng& rng, int rows, int cols, int cell_px) {
  const int grid_rows = std::max(1, (rows + cell_px - 1) / cell_px);
  const int grid_cols = std::max(1, (cols + cell_px - 1) / cell_px);
  cv::Mat grid(grid_rows, grid_cols, CV_32F);
  for (int r = 0; r < grid_rows; ++r) {
    for (int c = 0; c < grid_cols; ++c) {
      grid.at<float>(r, c) = static_cast<float>(uniform(rng, -1.0, 1.0));
    }
  }
  // Wrapping the grid by two cells before the bicubic upsampling makes the result periodic with the grid.
  constexpr int kPad = 2;
  cv::Mat padded;
  cv::copyMakeBorder(grid, padded, kPad, kPad, kPad, kPad, cv::BORDER_WRAP);
  cv::Mat upsampled;
  cv::resize(padded, upsampled, cv::Size(padded.cols * cell_px, padded.rows * cell_px), 0, 0, cv::INTER_CUBIC);
  return upsampled(cv::Rect(kPad * cell_px, kPad * cell_px, cols, rows)).clone();
}

// Multi-octave noise in [-1, 1] roughly, coarsest octave first, amplitudes halving with the cell size.
cv::Mat fractal_noise(Rng& rng, int rows, int cols, int finest_cell_px, int octaves) {
  cv::Mat sum = cv::Mat::zeros(rows, cols, CV_32F);
  double amplitude = 1.0;
  double total = 0.0;
  int cell = finest_cell_px << (octaves - 1);
  for (int k = 0; k < octaves; ++k, cell /= 2, amplitude *= 0.6) {
    sum += amplitude * noise_octave(rng, rows, cols, std::max(cell, 1));
    total += amplitude;
  }
  return sum / total;
}

cv::Scalar grey(double level) { return cv::Scalar(std::clamp(level, 0.0, 255.0)); }

// A filled random polygon (3 to 7 vertices) around `center` of radius about `size`.
void draw_polygon(cv::Mat& image, Rng& rng, cv::Point2d center, double size, double level) {
  const int vertices = uniform_int(rng, 3, 7);
  const double phase = uniform(rng, 0.0, 2.0 * CV_PI);
  std::vector<cv::Point> points;
  for (int k = 0; k < vertices; ++k) {
    const double angle = phase + 2.0 * CV_PI * (k + uniform(rng, -0.3, 0.3)) / vertices;
    const double radius = size * uniform(rng, 0.5, 1.0);
    points.emplace_back(cv::Point2d(center.x + radius * std::cos(angle), center.y + radius * std::sin(angle)));
  }
  cv::fillPoly(image, std::vector<std::vector<cv::Point>>{points}, grey(level), cv::LINE_AA);
}

void draw_glyphs(cv::Mat& image, Rng& rng, cv::Point2d origin, double size, double level) {
  static constexpr char kAlphabet[] = "ABCDEFGHJKLMNPQRSTUVWXYZ0123456789#&@%";
  std::string text;
  const int length = uniform_int(rng, 2, 8);
  for (int k = 0; k < length; ++k) {
    text += kAlphabet[uniform_int(rng, 0, static_cast<int>(sizeof(kAlphabet)) - 2)];
  }
  const int fonts[] = {cv::FONT_HERSHEY_SIMPLEX, cv::FONT_HERSHEY_DUPLEX, cv::FONT_HERSHEY_COMPLEX,
                       cv::FONT_HERSHEY_TRIPLEX};
  const double scale = size / 22.0;  // Hershey glyphs are about 22 px tall at scale 1
  const int thickness = std::max(1, static_cast<int>(std::lround(scale * uniform(rng, 1.0, 3.0))));
  cv::putText(image, text, origin, fonts[uniform_int(rng, 0, 3)], scale, grey(level), thickness, cv::LINE_AA);
}

}  // namespace

cv::Mat make_value_noise(std::uint64_t seed, int rows, int cols, int finest_cell_px, double mean, double amplitude) {
  if (rows < 1 || cols < 1 || finest_cell_px < 1) {
    throw InputError("make_value_noise: sizes must be ≥ 1 px (rows " + std::to_string(rows) + ", cols " +
                     std::to_string(cols) + ", cell " + std::to_string(finest_cell_px) + ")");
  }
  Rng rng(seed);
  const int octaves = 5;
  cv::Mat noise = fractal_noise(rng, rows, cols, finest_cell_px, octaves);
  cv::Mat texture;
  noise.convertTo(texture, CV_8U, 2.0 * amplitude, mean);
  return texture;
}

cv::Mat make_procedural_poster(std::uint64_t seed, int width_px, int height_px) {
  if (width_px < 16 || height_px < 16 || width_px > 4096 || height_px > 4096) {
    throw InputError("procedural poster size must be in [16, 4096] px (got " + std::to_string(width_px) + " x " +
                     std::to_string(height_px) + ")");
  }
  Rng rng(seed);
  const double extent = std::min(width_px, height_px);

  // Background: a mid-grey with broad shading, so that even flat regions carry some gradient.
  cv::Mat background = fractal_noise(rng, height_px, width_px, std::max(2, width_px / 64), 5);
  cv::Mat poster;
  background.convertTo(poster, CV_8U, 60.0, uniform(rng, 110.0, 150.0));

  // Shapes from the largest scale down: each scale holds more shapes than the one above, so that a
  // detector finds structure whether the poster fills the image or covers a few dozen pixels.
  for (int level = 0; level < 6; ++level) {
    const double size = extent / (3.0 * std::pow(1.9, level));
    const int count = 3 + 4 * level * level;
    for (int k = 0; k < count; ++k) {
      // One draw per statement: a call's arguments are evaluated in the compiler's order, and a seed must give
      // the same texture from every compiler (this is gcc's order, the last argument first).
      const double center_y = uniform(rng, 0.0, height_px);
      const cv::Point2d center(uniform(rng, 0.0, width_px), center_y);
      const double level_grey = uniform(rng, 0.0, 1.0) < 0.5 ? uniform(rng, 0.0, 90.0) : uniform(rng, 165.0, 255.0);
      switch (uniform_int(rng, 0, 4)) {
        case 0:
          cv::circle(poster, center, std::max(1, static_cast<int>(size * uniform(rng, 0.4, 1.0))), grey(level_grey),
                     cv::FILLED, cv::LINE_AA);
          break;
        case 1:
          draw_polygon(poster, rng, center, size, level_grey);
          break;
        case 2: {
          const double box_height = size * uniform(rng, 0.3, 1.0);
          const cv::Size2f box(static_cast<float>(size * uniform(rng, 0.5, 2.0)), static_cast<float>(box_height));
          cv::Point2f corners[4];
          cv::RotatedRect(center, box, static_cast<float>(uniform(rng, 0.0, 180.0))).points(corners);
          std::vector<cv::Point> points(corners, corners + 4);
          cv::fillPoly(poster, std::vector<std::vector<cv::Point>>{points}, grey(level_grey), cv::LINE_AA);
          break;
        }
        case 3: {
          const double angle = uniform(rng, 0.0, CV_PI);
          const cv::Point2d half(size * std::cos(angle), size * std::sin(angle));
          const int thickness = std::max(1, static_cast<int>(size * uniform(rng, 0.05, 0.2)));
          cv::line(poster, center - half, center + half, grey(level_grey), thickness, cv::LINE_AA);
          break;
        }
        default:
          draw_glyphs(poster, rng, center, size, level_grey);
          break;
      }
    }
  }

  // A dark frame with a light margin: real posters have crisp borders, which help the tracker too.
  const int margin = std::max(2, static_cast<int>(extent * 0.03));
  cv::rectangle(poster, cv::Rect(0, 0, width_px, height_px), grey(235.0), margin, cv::LINE_8);
  cv::rectangle(poster, cv::Rect(margin, margin, width_px - 2 * margin, height_px - 2 * margin), grey(25.0),
                std::max(1, margin / 3), cv::LINE_8);
  // Anti-aliasing of the texture itself: the renderer samples it, so no edge should be a single-pixel step.
  cv::GaussianBlur(poster, poster, cv::Size(0, 0), 0.6);
  return poster;
}

}  // namespace vsnav::sim
