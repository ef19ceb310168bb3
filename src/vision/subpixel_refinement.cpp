#include "vsnav/vision/subpixel_refinement.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "vsnav/error.hpp"
#include "vsnav/vision/vision_parameters.hpp"

namespace vsnav::vision {

namespace {

constexpr int kMaxHalfWindow = kMaxSubpixelHalfWindow;
constexpr int kMaxSearch = kMaxSubpixelSearch;
constexpr int kMaxPatch = (2 * kMaxHalfWindow + 1) * (2 * kMaxHalfWindow + 1);
constexpr int kMaxRegion = (2 * (kMaxHalfWindow + kMaxSearch) + 1) * (2 * (kMaxHalfWindow + kMaxSearch) + 1);
constexpr int kMaxShifts = (2 * kMaxSearch + 1) * (2 * kMaxSearch + 1);
// A patch whose grey levels vary less than this (variance, [grey²]) has no texture to align on.
constexpr double kMinPatchVariance = 25.0;
// Lucas–Kanade: at most this many steps, stopping once a step is below kConvergedStepPx [px].
constexpr int kLucasKanadeIterations = 10;
constexpr double kConvergedStepPx = 0.005;
// det H / (trace H)² below this: the patch is an edge, its position along the edge unobserved (≤ ¼ for a corner).
constexpr double kMinDeterminantRatio = 0.01;

// Bilinear grey level at (x, y); the caller keeps (x, y) at least one pixel inside the image.
double sample(const cv::Mat& image, double x, double y) {
  const int x0 = static_cast<int>(std::floor(x));
  const int y0 = static_cast<int>(std::floor(y));
  const double ax = x - x0;
  const double ay = y - y0;
  const std::uint8_t* row0 = image.ptr<std::uint8_t>(y0);
  const std::uint8_t* row1 = image.ptr<std::uint8_t>(y0 + 1);
  return (1.0 - ay) * ((1.0 - ax) * row0[x0] + ax * row0[x0 + 1]) + ay * ((1.0 - ax) * row1[x0] + ax * row1[x0 + 1]);
}

bool patch_inside(const cv::Mat& image, const Eigen::Vector2d& centre, int reach) {
  return centre.x() - reach >= 0.0 && centre.y() - reach >= 0.0 && centre.x() + reach < image.cols - 1.0 &&
         centre.y() + reach < image.rows - 1.0;
}

// The zero-mean patch around `centre`, its values in `patch`; false when it has no texture.
bool zero_mean_patch(const cv::Mat& image, const Eigen::Vector2d& centre, int half, std::array<double, kMaxPatch>& patch) {
  int n = 0;
  double sum = 0.0;
  for (int dy = -half; dy <= half; ++dy) {
    for (int dx = -half; dx <= half; ++dx) {
      patch[n] = sample(image, centre.x() + dx, centre.y() + dy);
      sum += patch[n++];
    }
  }
  const double mean = sum / n;
  double variance = 0.0;
  for (int i = 0; i < n; ++i) {
    patch[i] -= mean;
    variance += patch[i] * patch[i];
  }
  return variance / n >= kMinPatchVariance;
}

}  // namespace

void SubpixelParams::validate() const {
  // Called for every refined match: the checks allocate nothing unless a value is wrong.
  subpixel_parameters().validate(*this, "stereo_odometry.subpixel");
}

std::optional<Eigen::Vector2d> refine_match(const cv::Mat& from, const Eigen::Vector2d& from_point, const cv::Mat& to,
                                            const Eigen::Vector2d& to_guess, RefineAxes axes,
                                            const SubpixelParams& params) {
  params.validate();
  if (from.type() != CV_8UC1 || to.type() != CV_8UC1) {
    throw InputError("refine_match: both images must be 8-bit grey");
  }
  const int half = params.half_window;
  const int search_x = params.search_px;
  const int search_y = axes == RefineAxes::both ? params.search_px : 0;
  if (!patch_inside(from, from_point, half + 1) || !patch_inside(to, to_guess, half + params.search_px)) {
    return std::nullopt;
  }
  std::array<double, kMaxPatch> reference{};
  std::array<double, kMaxPatch> candidate{};
  if (!zero_mean_patch(from, from_point, half, reference)) {
    return std::nullopt;
  }
  // The searched region of `to`, sampled once at the guess's sub-pixel offset: every integer shift's patch is
  // a block of it.
  const int reach_x = half + search_x;
  const int reach_y = half + search_y;
  const int region_width = 2 * reach_x + 1;
  std::array<double, kMaxRegion> region{};
  for (int y = -reach_y; y <= reach_y; ++y) {
    for (int x = -reach_x; x <= reach_x; ++x) {
      region[(y + reach_y) * region_width + (x + reach_x)] = sample(to, to_guess.x() + x, to_guess.y() + y);
    }
  }
  const int n = (2 * half + 1) * (2 * half + 1);
  // Zero-mean SSD of every integer shift: cost[(sy + search_y) · (2 search_x + 1) + (sx + search_x)].
  std::array<double, kMaxShifts> cost{};
  const int cost_width = 2 * search_x + 1;
  int best_x = 0;
  int best_y = 0;
  double best = std::numeric_limits<double>::infinity();
  for (int sy = -search_y; sy <= search_y; ++sy) {
    for (int sx = -search_x; sx <= search_x; ++sx) {
      double sum = 0.0;
      double sum_sq = 0.0;
      double cross = 0.0;
      int i = 0;
      for (int dy = -half; dy <= half; ++dy) {
        const double* row = &region[(sy + dy + reach_y) * region_width + (sx - half + reach_x)];
        for (int dx = 0; dx <= 2 * half; ++dx, ++i) {
          sum += row[dx];
          sum_sq += row[dx] * row[dx];
          cross += row[dx] * reference[i];
        }
      }
      // Σ(c − c̄ − r)² with Σr = 0 and Σr² dropped (the same for every shift).
      const double ssd = sum_sq - sum * sum / n - 2.0 * cross;
      cost[(sy + search_y) * cost_width + (sx + search_x)] = ssd;
      if (ssd < best) {
        best = ssd;
        best_x = sx;
        best_y = sy;
      }
    }
  }
  if (std::abs(best_x) == search_x || (search_y > 0 && std::abs(best_y) == search_y)) {
    return std::nullopt;
  }
  // From the best integer shift, inverse-compositional Lucas–Kanade on the zero-mean patch difference: the
  // reference's gradients g and its Gauss–Newton matrix H = Σ g gᵀ are computed once; each step solves
  // H Δ = Σ g (T(x + p) − R(x)) and moves p ← p − Δ.
  std::array<double, kMaxPatch> gradient_x{};
  std::array<double, kMaxPatch> gradient_y{};
  double hxx = 0.0;
  double hxy = 0.0;
  double hyy = 0.0;
  {
    int i = 0;
    for (int dy = -half; dy <= half; ++dy) {
      for (int dx = -half; dx <= half; ++dx, ++i) {
        const double x = from_point.x() + dx;
        const double y = from_point.y() + dy;
        gradient_x[i] = 0.5 * (sample(from, x + 1.0, y) - sample(from, x - 1.0, y));
        gradient_y[i] = search_y > 0 ? 0.5 * (sample(from, x, y + 1.0) - sample(from, x, y - 1.0)) : 0.0;
        hxx += gradient_x[i] * gradient_x[i];
        hxy += gradient_x[i] * gradient_y[i];
        hyy += gradient_y[i] * gradient_y[i];
      }
    }
  }
  const double determinant = hxx * hyy - hxy * hxy;
  if (!(hxx > 0.0) || (search_y > 0 && !(determinant > kMinDeterminantRatio * (hxx + hyy) * (hxx + hyy)))) {
    return std::nullopt;  // an edge along the searched direction(s): the position along it is not observed
  }
  const Eigen::Vector2d start = to_guess + Eigen::Vector2d(best_x, best_y);
  Eigen::Vector2d refined = start;
  for (int iteration = 0; iteration < kLucasKanadeIterations; ++iteration) {
    if (!patch_inside(to, refined, half)) {
      return std::nullopt;
    }
    double mean = 0.0;
    std::array<double, kMaxPatch>& values = candidate;
    int i = 0;
    for (int dy = -half; dy <= half; ++dy) {
      for (int dx = -half; dx <= half; ++dx, ++i) {
        values[i] = sample(to, refined.x() + dx, refined.y() + dy);
        mean += values[i];
      }
    }
    mean /= n;
    double bx = 0.0;
    double by = 0.0;
    for (i = 0; i < n; ++i) {
      const double e = values[i] - mean - reference[i];
      bx += gradient_x[i] * e;
      by += gradient_y[i] * e;
    }
    Eigen::Vector2d step;
    if (search_y > 0) {
      step = {(hyy * bx - hxy * by) / determinant, (hxx * by - hxy * bx) / determinant};
    } else {
      step = {bx / hxx, 0.0};
    }
    refined -= step;
    if (step.squaredNorm() < kConvergedStepPx * kConvergedStepPx) {
      break;
    }
  }
  if ((refined - start).cwiseAbs().maxCoeff() > 1.0) {
    return std::nullopt;  // wandered off the integer minimum: no consistent sub-pixel optimum
  }
  return refined;
}

}  // namespace vsnav::vision
