#include "vision/previous_esm_tracker.hpp"

#include <Eigen/Geometry>
#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "vsnav/error.hpp"
#include "vsnav/vision/poster_quad.hpp"

namespace vsnav::testutil {

using vision::is_plausible_poster_image;
using vision::signed_area;
namespace {

constexpr float kOutside = std::numeric_limits<float>::quiet_NaN();
constexpr int kMinSamplesFinest = 64;   // below this the 10 unknowns are poorly constrained
constexpr int kMinSamplesCoarse = 100;  // a coarser level with fewer samples is dropped

// Bilinear grey level of an 8-bit image at (x, y) [px], NaN outside [0, w−1) × [0, h−1).
inline float sample_bilinear(const cv::Mat& image, double x, double y) {
  if (!(x >= 0.0 && y >= 0.0 && x < image.cols - 1 && y < image.rows - 1)) {
    return kOutside;
  }
  const int x0 = static_cast<int>(x);
  const int y0 = static_cast<int>(y);
  const float fx = static_cast<float>(x - x0);
  const float fy = static_cast<float>(y - y0);
  const std::uint8_t* row0 = image.ptr<std::uint8_t>(y0) + x0;
  const std::uint8_t* row1 = row0 + image.step[0];
  const float top = row0[0] + fx * (static_cast<float>(row0[1]) - row0[0]);
  const float bottom = row1[0] + fx * (static_cast<float>(row1[1]) - row1[0]);
  return top + fy * (bottom - top);
}

// Pixel coordinates at pyramid level l from full-resolution ones: pixel k of level l covers full-resolution
// pixels 2^l k … 2^l (k + 1) − 1, so x_l = (x + ½) 2^−l − ½.
Eigen::Matrix3d level_from_full(double scale) {
  Eigen::Matrix3d S;
  S << scale, 0.0, 0.5 * scale - 0.5, 0.0, scale, 0.5 * scale - 0.5, 0.0, 0.0, 1.0;
  return S;
}

// The sl(3) generators of THESIS §3 (8 parameters): translations, rotation/shear, scalings, projective terms.
Eigen::Matrix3d sl3_matrix(const Eigen::Matrix<double, 8, 1>& x) {
  Eigen::Matrix3d A;
  A << x(4), x(2), x(0), x(3), -x(4) - x(5), x(1), x(6), x(7), x(5);
  return A;
}

void require_grey(const cv::Mat& image, const char* what) {
  if (image.empty()) {
    throw InputError(std::string(what) + " is empty");
  }
  if (image.type() != CV_8UC1) {
    throw InputError(std::string(what) + " must be an 8-bit single-channel (grey) image");
  }
}

}  // namespace

PreviousEsmTracker::PreviousEsmTracker(const cv::Mat& reference, const Quad& ref_corners,
                       const EsmParams& params)
    : params_(params), ref_corners_(ref_corners) {
  params_.validate();
  require_grey(reference, "the reference image");
  double x_min = std::numeric_limits<double>::infinity();
  double x_max = -x_min;
  double y_min = x_min;
  double y_max = -x_min;
  for (const Eigen::Vector2d& c : ref_corners_) {
    if (!c.allFinite() || c.x() < 0.0 || c.y() < 0.0 || c.x() > reference.cols - 1 || c.y() > reference.rows - 1) {
      throw InputError("the poster's reference corners must lie inside the " + std::to_string(reference.cols) + "×" +
                       std::to_string(reference.rows) + " reference image");
    }
    x_min = std::min(x_min, c.x());
    x_max = std::max(x_max, c.x());
    y_min = std::min(y_min, c.y());
    y_max = std::max(y_max, c.y());
  }
  if (std::abs(signed_area(ref_corners_)) < 1.0 || !is_plausible_poster_image(Eigen::Matrix3d::Identity(), ref_corners_)) {
    throw InputError("the poster's reference corners must form a convex quadrilateral, in order around it");
  }
  // Normalized template coordinates: centred on the region, ±1 over its larger side, so that the sl(3)
  // parameters are of comparable size and the 10×10 normal equations well conditioned.
  const Eigen::Vector2d centre(0.5 * (x_min + x_max), 0.5 * (y_min + y_max));
  norm_unit_px_ = std::max(0.5 * std::max(x_max - x_min, y_max - y_min), 1.0);
  norm_from_ref_ << 1.0 / norm_unit_px_, 0.0, -centre.x() / norm_unit_px_, 0.0, 1.0 / norm_unit_px_,
      -centre.y() / norm_unit_px_, 0.0, 0.0, 1.0;
  ref_from_norm_ = norm_from_ref_.inverse();

  std::vector<cv::Mat> ref_pyramid;
  cv::buildPyramid(reference, ref_pyramid, params_.pyramid_levels - 1);
  std::vector<cv::Point2f> polygon;
  for (const Eigen::Vector2d& c : ref_corners_) {
    polygon.emplace_back(static_cast<float>(c.x()), static_cast<float>(c.y()));
  }
  for (int l = 0; l < params_.pyramid_levels; ++l) {
    Level level;
    level.scale = std::ldexp(1.0, -l);
    const double spacing_px = params_.sampling_step / level.scale;  // full-resolution pixels between samples
    level.cols = static_cast<int>(std::floor((x_max - x_min) / spacing_px)) + 1;
    level.rows = static_cast<int>(std::floor((y_max - y_min) / spacing_px)) + 1;
    if (level.cols < 3 || level.rows < 3) {
      break;
    }
    const cv::Mat& image = ref_pyramid[static_cast<std::size_t>(l)];
    level.value.resize(static_cast<std::size_t>(level.cols) * static_cast<std::size_t>(level.rows));
    std::vector<bool> inside(level.value.size());
    for (int i = 0; i < level.cols; ++i) {
      level.u.push_back(static_cast<float>((x_min + i * spacing_px - centre.x()) / norm_unit_px_));
    }
    for (int j = 0; j < level.rows; ++j) {
      level.v.push_back(static_cast<float>((y_min + j * spacing_px - centre.y()) / norm_unit_px_));
    }
    for (int j = 0; j < level.rows; ++j) {
      for (int i = 0; i < level.cols; ++i) {
        const double x = x_min + i * spacing_px;
        const double y = y_min + j * spacing_px;
        const auto k = static_cast<std::size_t>(j * level.cols + i);
        level.value[k] = sample_bilinear(image, (x + 0.5) * level.scale - 0.5, (y + 0.5) * level.scale - 0.5);
        inside[k] = !std::isnan(level.value[k]) &&
                    cv::pointPolygonTest(polygon, cv::Point2f(static_cast<float>(x), static_cast<float>(y)), false) >= 0;
      }
    }
    // The same central difference on the template grid as on the warped current image (ESM needs both
    // gradients from one operator), in normalized units.
    const float spacing_norm = static_cast<float>(spacing_px / norm_unit_px_);
    double sum = 0.0;
    double sum_sq = 0.0;
    for (int j = 1; j + 1 < level.rows; ++j) {
      for (int i = 1; i + 1 < level.cols; ++i) {
        const int k = j * level.cols + i;
        const auto at = [&](int index) { return inside[static_cast<std::size_t>(index)]; };
        if (!at(k) || !at(k - 1) || !at(k + 1) || !at(k - level.cols) || !at(k + level.cols)) {
          continue;
        }
        const auto T = [&](int index) { return level.value[static_cast<std::size_t>(index)]; };
        level.active.push_back(k);
        level.grad_u.push_back((T(k + 1) - T(k - 1)) / (2.0f * spacing_norm));
        level.grad_v.push_back((T(k + level.cols) - T(k - level.cols)) / (2.0f * spacing_norm));
        sum += T(k);
        sum_sq += static_cast<double>(T(k)) * T(k);
      }
    }
    const auto count = static_cast<double>(level.active.size());
    if (count < (l == 0 ? kMinSamplesFinest : kMinSamplesCoarse)) {
      if (l == 0) {
        throw InputError("the poster region is too small to track (" + std::to_string(level.active.size()) +
                         " template samples at sampling_step " + std::to_string(params_.sampling_step) +
                         "; at least " + std::to_string(kMinSamplesFinest) + " are needed)");
      }
      break;
    }
    level.value_mean = sum / count;
    level.value_std = std::sqrt(std::max(sum_sq / count - level.value_mean * level.value_mean, 0.0));
    if (l == 0 && level.value_std < 1.0) {
      throw InputError("the poster region of the reference image has no texture (grey-level spread below 1)");
    }
    levels_.push_back(std::move(level));
  }
  const Level& finest = levels_.front();
  warped_.resize(finest.value.size());
  jacobian_.resize(static_cast<Eigen::Index>(finest.active.size()), 10);
  residual_.resize(static_cast<Eigen::Index>(finest.active.size()));
  abs_residuals_.reserve(finest.active.size());
}

void PreviousEsmTracker::warp_grid(const Level& level, const cv::Mat& image, const Eigen::Matrix3d& level_H_norm) {
  const Eigen::Vector3d c0 = level_H_norm.col(0);
  for (int j = 0; j < level.rows; ++j) {
    const Eigen::Vector3d row_base = level_H_norm.col(1) * level.v[static_cast<std::size_t>(j)] + level_H_norm.col(2);
    float* out = warped_.data() + static_cast<std::ptrdiff_t>(j) * level.cols;
    for (int i = 0; i < level.cols; ++i) {
      const Eigen::Vector3d p = row_base + c0 * level.u[static_cast<std::size_t>(i)];
      out[i] = p.z() > 0.0 ? sample_bilinear(image, p.x() / p.z(), p.y() / p.z()) : kOutside;
    }
  }
}

PreviousEsmTracker::LevelOutcome PreviousEsmTracker::refine_on_level(int level_index, const cv::Mat& image,
                                                      Eigen::Matrix3d& cur_H_norm, double& gain, double& bias) {
  const Level& level = levels_[static_cast<std::size_t>(level_index)];
  const Eigen::Matrix3d S = level_from_full(level.scale);
  const auto n_active = static_cast<Eigen::Index>(level.active.size());
  const int unknowns = params_.estimate_gain_bias ? 10 : 8;
  const float spacing_norm =
      static_cast<float>(params_.sampling_step / level.scale / norm_unit_px_);
  const float inv_two_spacing = 1.0f / (2.0f * spacing_norm);
  // Template corners in normalized coordinates, to measure how far each increment moves the poster.
  std::array<Eigen::Vector3d, 4> corners_norm;
  for (std::size_t c = 0; c < 4; ++c) {
    corners_norm[c] = norm_from_ref_ * ref_corners_[c].homogeneous();
  }
  LevelOutcome outcome;
  auto J = jacobian_.topRows(n_active);
  auto r = residual_.head(n_active);
  for (int iteration = 0; iteration < params_.max_iterations; ++iteration) {
    ++outcome.iterations;
    const Eigen::Matrix3d level_H = S * cur_H_norm;
    warp_grid(level, image, level_H);
    const float a = static_cast<float>(gain);
    const float b = static_cast<float>(bias);
    int valid = 0;
    abs_residuals_.clear();
    const int cols = level.cols;
    for (Eigen::Index s = 0; s < n_active; ++s) {
      const int k = level.active[static_cast<std::size_t>(s)];
      const float w = warped_[static_cast<std::size_t>(k)];
      const float w_left = warped_[static_cast<std::size_t>(k - 1)];
      const float w_right = warped_[static_cast<std::size_t>(k + 1)];
      const float w_up = warped_[static_cast<std::size_t>(k - cols)];
      const float w_down = warped_[static_cast<std::size_t>(k + cols)];
      if (std::isnan(w) || std::isnan(w_left) || std::isnan(w_right) || std::isnan(w_up) || std::isnan(w_down)) {
        J.row(s).setZero();  // masked: outside the current image
        r(s) = 0.0f;
        continue;
      }
      ++valid;
      const float T = level.value[static_cast<std::size_t>(k)];
      // ESM: the mean of the current image's gradient and the (illumination-scaled) template's.
      const float gx = 0.5f * ((w_right - w_left) * inv_two_spacing + a * level.grad_u[static_cast<std::size_t>(s)]);
      const float gy = 0.5f * ((w_down - w_up) * inv_two_spacing + a * level.grad_v[static_cast<std::size_t>(s)]);
      const float u = level.u[static_cast<std::size_t>(k % cols)];
      const float v = level.v[static_cast<std::size_t>(k / cols)];
      const float radial = gx * u + gy * v;
      // ∇ · ∂π(exp(A) p)/∂x at x = 0, one column per generator of sl3_matrix.
      J(s, 0) = gx;
      J(s, 1) = gy;
      J(s, 2) = gx * v;
      J(s, 3) = gy * u;
      J(s, 4) = gx * u - gy * v;
      J(s, 5) = -gx * u - 2.0f * gy * v;
      J(s, 6) = -u * radial;
      J(s, 7) = -v * radial;
      J(s, 8) = params_.estimate_gain_bias ? -T : 0.0f;
      J(s, 9) = params_.estimate_gain_bias ? -1.0f : 0.0f;
      r(s) = w - (a * T + b);
      if (params_.robust_cutoff > 0.0) {
        abs_residuals_.push_back(std::abs(r(s)));
      }
    }
    if (valid < 2 * unknowns) {
      outcome.finite = false;
      return outcome;
    }
    if (params_.robust_cutoff > 0.0) {
      reweight(J, r);
    }
    // The normal equations as one float matrix product (vectorized by Eigen), solved in double.
    const Eigen::Matrix<float, 10, 10> JtJ_f = J.transpose() * J;
    const Eigen::Matrix<float, 10, 1> Jtr_f = J.transpose() * r;
    const Eigen::Matrix<double, 10, 10> JtJ = JtJ_f.cast<double>();
    const Eigen::Matrix<double, 10, 1> Jtr = Jtr_f.cast<double>();
    Eigen::Matrix<double, 10, 1> step = Eigen::Matrix<double, 10, 1>::Zero();
    step.head(unknowns) = -JtJ.topLeftCorner(unknowns, unknowns).ldlt().solve(Jtr.head(unknowns));
    if (!step.allFinite()) {
      outcome.finite = false;
      return outcome;
    }
    const Eigen::Matrix3d updated = cur_H_norm * sl3_matrix(step.head<8>()).exp();
    double largest_move = 0.0;
    for (const Eigen::Vector3d& c : corners_norm) {
      const Eigen::Vector2d before = (level_H * c).hnormalized();
      const Eigen::Vector2d after = (S * updated * c).hnormalized();
      largest_move = std::max(largest_move, (after - before).norm());
    }
    cur_H_norm = updated;
    gain += step(8);
    bias += step(9);
    if (!std::isfinite(largest_move)) {
      outcome.finite = false;
      return outcome;
    }
    if (largest_move < params_.convergence_px) {
      break;
    }
  }
  return outcome;
}

void PreviousEsmTracker::reweight(Eigen::Ref<Eigen::Matrix<float, Eigen::Dynamic, 10>> J, Eigen::Ref<Eigen::VectorXf> r) {
  // Robust scale: σ = 1.4826 · median |r| over the valid samples (collected by refine_on_level; masked
  // samples have zero rows, which any weight keeps zero).
  if (abs_residuals_.empty()) {
    return;
  }
  const auto middle = abs_residuals_.begin() + static_cast<std::ptrdiff_t>(abs_residuals_.size() / 2);
  std::nth_element(abs_residuals_.begin(), middle, abs_residuals_.end());
  // A floor of one grey level: a perfect fit must not turn sensor noise into outliers.
  const float cutoff = static_cast<float>(params_.robust_cutoff) * std::max(1.4826f * *middle, 1.0f);
  const float inv_cutoff_sq = 1.0f / (cutoff * cutoff);
  // Tukey's biweight w = (1 − (r/c)²)² for |r| < c, else 0; IRLS scales each row by √w = 1 − (r/c)².
  for (Eigen::Index s = 0; s < r.size(); ++s) {
    const float t = r(s) * r(s) * inv_cutoff_sq;
    const float root_weight = t < 1.0f ? 1.0f - t : 0.0f;
    J.row(s) *= root_weight;
    r(s) *= root_weight;
  }
}

EsmResult PreviousEsmTracker::track(const cv::Mat& current, const Eigen::Matrix3d& cur_H_ref_guess) {
  require_grey(current, "the current image");
  if (!cur_H_ref_guess.allFinite()) {
    throw InputError("the initial homography has a non-finite entry");
  }
  const int levels = static_cast<int>(levels_.size());
  cv::buildPyramid(current, pyramid_, levels - 1);
  EsmResult result;
  Eigen::Matrix3d cur_H_norm = cur_H_ref_guess * ref_from_norm_;

  // Illumination start: match the mean and spread of the warped image to the template's at the coarsest
  // level, so that a large gain change does not masquerade as motion.
  double gain = 1.0;
  double bias = 0.0;
  const auto statistics = [&](int level_index, const Eigen::Matrix3d& H) {
    const Level& level = levels_[static_cast<std::size_t>(level_index)];
    warp_grid(level, pyramid_[static_cast<std::size_t>(level_index)], level_from_full(level.scale) * H);
    double sw = 0.0, sww = 0.0, st = 0.0, stt = 0.0, swt = 0.0;
    int n = 0;
    for (const int k : level.active) {
      const double w = warped_[static_cast<std::size_t>(k)];
      if (std::isnan(w)) {
        continue;
      }
      const double t = level.value[static_cast<std::size_t>(k)];
      sw += w;
      sww += w * w;
      st += t;
      stt += t * t;
      swt += w * t;
      ++n;
    }
    struct Stats {
      int visible;
      double mean_w, std_w, mean_t, std_t, zncc;
    } s{n, 0, 0, 0, 0, 0};
    if (n > 1) {
      s.mean_w = sw / n;
      s.mean_t = st / n;
      const double var_w = std::max(sww / n - s.mean_w * s.mean_w, 0.0);
      const double var_t = std::max(stt / n - s.mean_t * s.mean_t, 0.0);
      s.std_w = std::sqrt(var_w);
      s.std_t = std::sqrt(var_t);
      const double cov = swt / n - s.mean_w * s.mean_t;
      s.zncc = (var_w > 0 && var_t > 0) ? cov / (s.std_w * s.std_t) : 0.0;
    }
    return s;
  };
  if (params_.estimate_gain_bias) {
    const auto start = statistics(levels - 1, cur_H_norm);
    if (start.visible > 1 && start.std_t > 0.0 && start.std_w > 0.0) {
      gain = start.std_w / start.std_t;
      bias = start.mean_w - gain * start.mean_t;
    }
  }
  for (int l = levels - 1; l >= 0; --l) {
    const LevelOutcome outcome = refine_on_level(l, pyramid_[static_cast<std::size_t>(l)], cur_H_norm, gain, bias);
    result.iterations += outcome.iterations;
    if (!outcome.finite) {
      result.cur_H_ref = cur_H_ref_guess;
      return result;  // lost: the poster left the image, or the problem degenerated
    }
  }
  Eigen::Matrix3d cur_H_ref = cur_H_norm * norm_from_ref_;
  cur_H_ref /= cur_H_ref(2, 2);
  result.cur_H_ref = cur_H_ref;
  result.gain = gain;
  result.bias = bias;
  const auto health = statistics(0, cur_H_norm);
  result.zncc = health.zncc;
  result.visible_fraction = static_cast<double>(health.visible) / static_cast<double>(levels_.front().active.size());
  const bool healthy = health.zncc >= params_.min_zncc && result.visible_fraction >= params_.min_visible_fraction &&
                       cur_H_ref.allFinite() && is_plausible_poster_image(cur_H_ref, ref_corners_);
  result.status = healthy ? TrackStatus::tracked : TrackStatus::lost;
  return result;
}

}  // namespace vsnav::testutil
