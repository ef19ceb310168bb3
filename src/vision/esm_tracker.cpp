#include "vsnav/vision/esm_tracker.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string>

#include "esm_ssd_cost.hpp"
#include "sl3_warp.hpp"
#include "vsnav/error.hpp"
#include "vsnav/vision/poster_quad.hpp"
#include "vsnav/vision/vision_parameters.hpp"

namespace vsnav::vision {
namespace {

constexpr float kOutside = std::numeric_limits<float>::quiet_NaN();
constexpr int kMinSamplesFinest = 64;   // below this the 10 unknowns are poorly constrained
constexpr int kMinSamplesCoarse = 100;  // a coarser level with fewer samples is dropped
constexpr int kScaleLevels = 3;         // template levels beyond the image pyramid: posters down to 1/8 of their reference size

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

// Grey level and gradient [grey level / px] of an 8-bit image at (x, y), the gradient a central difference over
// ±1 px of the bilinear interpolant. Requires (x, y) in [1, w − 2) × [1, h − 2) (not checked).
struct PixelSample {
  float value;
  float dx;
  float dy;
};

inline PixelSample sample_inside(const std::uint8_t* data, std::ptrdiff_t stride, float x, float y) {
  const int x0 = static_cast<int>(x);
  const int y0 = static_cast<int>(y);
  const float fx = x - static_cast<float>(x0);
  const float fy = y - static_cast<float>(y0);
  const float gx = 1.0f - fx;
  const float gy = 1.0f - fy;
  const std::uint8_t* r0 = data + static_cast<std::ptrdiff_t>(y0) * stride + x0;  // row y0, column x0
  const std::uint8_t* rm = r0 - stride;
  const std::uint8_t* r1 = r0 + stride;
  const std::uint8_t* r2 = r1 + stride;
  const auto at = [](const std::uint8_t* row, int dx) { return static_cast<float>(row[dx]); };
  PixelSample s{};
  s.value = gy * (gx * at(r0, 0) + fx * at(r0, 1)) + fy * (gx * at(r1, 0) + fx * at(r1, 1));
  s.dx = 0.5f * (gy * (gx * (at(r0, 1) - at(r0, -1)) + fx * (at(r0, 2) - at(r0, 0))) +
                 fy * (gx * (at(r1, 1) - at(r1, -1)) + fx * (at(r1, 2) - at(r1, 0))));
  s.dy = 0.5f * (gx * (gy * (at(r1, 0) - at(rm, 0)) + fy * (at(r2, 0) - at(r0, 0))) +
                 fx * (gy * (at(r1, 1) - at(rm, 1)) + fy * (at(r2, 1) - at(r0, 1))));
  return s;
}

// The same with its bounds checked: nullopt unless (x, y) lies in [1, w − 2) × [1, h − 2).
inline std::optional<PixelSample> sample_with_gradient(const cv::Mat& image, double x, double y) {
  if (!(x >= 1.0 && y >= 1.0 && x < image.cols - 2 && y < image.rows - 2)) {
    return std::nullopt;
  }
  return sample_inside(image.ptr<std::uint8_t>(), static_cast<std::ptrdiff_t>(image.step[0]), static_cast<float>(x),
                       static_cast<float>(y));
}

// Pixel coordinates at pyramid level l from full-resolution ones: cv::pyrDown centres its 5-tap Gaussian on
// pixel 2k of the finer level for pixel k, so x_l = x 2^−l. (The exact convention matters once a template
// level meets a different image level; within one level a shared offset would cancel.)
Eigen::Matrix3d level_from_full(double scale) {
  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
  S(0, 0) = scale;
  S(1, 1) = scale;
  return S;
}

void require_grey(const cv::Mat& image, const char* what) {
  if (image.empty()) {
    throw InputError(std::string(what) + " is empty");
  }
  if (image.type() != CV_8UC1) {
    throw InputError(std::string(what) + " must be an 8-bit single-channel (grey) image");
  }
}

// Every corner of the poster maps in front of the camera (positive homogeneous coordinate), and h33 > 0: the
// sign convention of a normalized homography.
bool maps_poster_in_front(const Eigen::Matrix3d& cur_H_ref, const Quad& ref_corners) {
  if (!(cur_H_ref(2, 2) > 0.0)) {
    return false;
  }
  return std::all_of(ref_corners.begin(), ref_corners.end(),
                     [&](const Eigen::Vector2d& c) { return (cur_H_ref.row(2).dot(c.homogeneous())) > 0.0; });
}

}  // namespace

int pyramid_levels_for_poster(const Eigen::Matrix3d& cur_H_ref, const Quad& ref_corners, double min_level_size_px,
                              int max_levels) {
  if (!(min_level_size_px > 0.0) || max_levels < 1) {
    throw InputError("pyramid_levels_for_poster: min_level_size_px must be > 0 and max_levels ≥ 1");
  }
  const auto seen = map_quad(cur_H_ref, ref_corners);
  if (!seen) {
    return 1;
  }
  const double size_px = std::sqrt(std::abs(signed_area(*seen)));
  const double levels_fitting = 1.0 + std::floor(std::log2(size_px / min_level_size_px));
  if (!(levels_fitting >= 1.0)) {
    return 1;
  }
  return std::min(static_cast<int>(std::min(levels_fitting, 64.0)), max_levels);
}

void EsmParams::validate() const {
  esm_parameters().validate(*this, "esm");
}

EsmTracker::EsmTracker(const cv::Mat& reference, const Quad& ref_corners,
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

  // The template's pyramid goes kScaleLevels further than the current image's, for posters seen smaller than
  // in the reference (a level is kept only while it has enough samples).
  const int template_levels = params_.pyramid_levels + (params_.match_scale ? kScaleLevels : 0);
  std::vector<cv::Mat> ref_pyramid;
  cv::buildPyramid(reference, ref_pyramid, template_levels - 1);
  std::vector<cv::Point2f> polygon;
  for (const Eigen::Vector2d& c : ref_corners_) {
    polygon.emplace_back(static_cast<float>(c.x()), static_cast<float>(c.y()));
  }
  for (int l = 0; l < template_levels; ++l) {
    Level level;
    level.scale = std::ldexp(1.0, -l);
    std::vector<float> u, v, value, grad_u, grad_v;
    const double spacing_px = params_.sampling_step / level.scale;  // full-resolution pixels between samples
    const int cols = static_cast<int>(std::floor((x_max - x_min) / spacing_px)) + 1;
    const int rows = static_cast<int>(std::floor((y_max - y_min) / spacing_px)) + 1;
    if (cols < 3 || rows < 3) {
      break;
    }
    const cv::Mat& image = ref_pyramid[static_cast<std::size_t>(l)];
    // Grid samples inside the poster; a sample is used when its four grid neighbours are inside too, so that
    // no sample's neighbourhood straddles the poster's edge (where the background differs between images).
    std::vector<bool> inside(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows));
    const auto x_of = [&](int i) { return x_min + i * spacing_px; };
    const auto y_of = [&](int j) { return y_min + j * spacing_px; };
    for (int j = 0; j < rows; ++j) {
      for (int i = 0; i < cols; ++i) {
        inside[static_cast<std::size_t>(j * cols + i)] =
            cv::pointPolygonTest(polygon, cv::Point2f(static_cast<float>(x_of(i)), static_cast<float>(y_of(j))), false) >= 0;
      }
    }
    // The template's gradient by the same operator as the current image's (a central difference over ±1 level
    // pixel of the bilinear interpolant): ESM's mean of the two gradients is second-order only when they agree.
    const float level_px_per_norm = static_cast<float>(norm_unit_px_ * level.scale);
    double sum = 0.0;
    double sum_sq = 0.0;
    for (int j = 1; j + 1 < rows; ++j) {
      for (int i = 1; i + 1 < cols; ++i) {
        const int k = j * cols + i;
        const auto at = [&](int index) { return inside[static_cast<std::size_t>(index)]; };
        if (!at(k) || !at(k - 1) || !at(k + 1) || !at(k - cols) || !at(k + cols)) {
          continue;
        }
        const double x = x_of(i) * level.scale;
        const double y = y_of(j) * level.scale;
        const auto sample = sample_with_gradient(image, x, y);
        if (!sample) {
          continue;
        }
        u.push_back(static_cast<float>((x_of(i) - centre.x()) / norm_unit_px_));
        v.push_back(static_cast<float>((y_of(j) - centre.y()) / norm_unit_px_));
        value.push_back(sample->value);
        grad_u.push_back(sample->dx * level_px_per_norm);
        grad_v.push_back(sample->dy * level_px_per_norm);
        sum += sample->value;
        sum_sq += static_cast<double>(sample->value) * sample->value;
      }
    }
    const auto to_array = [](const std::vector<float>& values) {
      return Eigen::ArrayXf(Eigen::Map<const Eigen::ArrayXf>(values.data(), static_cast<Eigen::Index>(values.size())));
    };
    level.u = to_array(u);
    level.v = to_array(v);
    level.value = to_array(value);
    level.grad_u = to_array(grad_u);
    level.grad_v = to_array(grad_v);
    const auto count = static_cast<double>(level.size());
    if (count < (l == 0 ? kMinSamplesFinest : kMinSamplesCoarse)) {
      if (l == 0) {
        throw InputError("the poster region is too small to track (" + std::to_string(level.size()) +
                         " template samples at sampling_step " + std::to_string(params_.sampling_step) +
                         "; at least " + std::to_string(kMinSamplesFinest) + " are needed)");
      }
      break;
    }
    const double mean = sum / count;
    if (l == 0 && std::sqrt(std::max(sum_sq / count - mean * mean, 0.0)) < 1.0) {
      throw InputError("the poster region of the reference image has no texture (grey-level spread below 1)");
    }
    levels_.push_back(std::move(level));
  }
  const auto finest = static_cast<Eigen::Index>(levels_.front().size());
  for (Eigen::ArrayXf* buffer : {&x_, &y_, &inv_z_, &value_, &image_dx_, &image_dy_, &mask_, &gx_, &gy_}) {
    buffer->resize(finest);
  }
  warped_.resize(static_cast<std::size_t>(finest));
  jacobian_.resize(finest, 10);
  residual_.resize(finest);
  abs_residuals_.reserve(static_cast<std::size_t>(finest));
}

void EsmTracker::warp_values(const Level& level, const cv::Mat& image, const Eigen::Matrix3d& level_H_norm) {
  const Eigen::Matrix3d& H = level_H_norm;
  for (Eigen::Index s = 0; s < level.u.size(); ++s) {
    const double u = level.u(s);
    const double v = level.v(s);
    const double z = H(2, 0) * u + H(2, 1) * v + H(2, 2);
    if (!(z > 0.0)) {
      warped_[static_cast<std::size_t>(s)] = kOutside;
      continue;
    }
    const double inv_z = 1.0 / z;
    warped_[static_cast<std::size_t>(s)] = sample_bilinear(image, (H(0, 0) * u + H(0, 1) * v + H(0, 2)) * inv_z,
                                 (H(1, 0) * u + H(1, 1) * v + H(1, 2)) * inv_z);
  }
}

EsmTracker::Statistics EsmTracker::statistics(const Level& level, const cv::Mat& image, double image_scale,
                                              const Eigen::Matrix3d& cur_H_norm) {
  warp_values(level, image, level_from_full(image_scale) * cur_H_norm);
  double sw = 0.0, sww = 0.0, st = 0.0, stt = 0.0, swt = 0.0;
  int n = 0;
  for (Eigen::Index s = 0; s < level.value.size(); ++s) {
    const double w = warped_[static_cast<std::size_t>(s)];
    if (std::isnan(w)) {
      continue;
    }
    const double t = level.value(s);
    sw += w;
    sww += w * w;
    st += t;
    stt += t * t;
    swt += w * t;
    ++n;
  }
  Statistics stats;
  stats.visible = n;
  if (n > 1) {
    stats.mean_warped = sw / n;
    stats.mean_template = st / n;
    const double var_w = std::max(sww / n - stats.mean_warped * stats.mean_warped, 0.0);
    const double var_t = std::max(stt / n - stats.mean_template * stats.mean_template, 0.0);
    stats.std_warped = std::sqrt(var_w);
    stats.std_template = std::sqrt(var_t);
    const double cov = swt / n - stats.mean_warped * stats.mean_template;
    stats.zncc = (var_w > 0 && var_t > 0) ? cov / (stats.std_warped * stats.std_template) : 0.0;
  }
  return stats;
}

void EsmTracker::sample_current(const Level& level, const cv::Mat& image, const Eigen::Matrix3d& level_H_norm) {
  const auto n = static_cast<Eigen::Index>(level.size());
  const Eigen::Matrix3f H = level_H_norm.cast<float>();
  // The projective warp of every sample, one division each (a loop the compiler vectorizes).
  auto x = x_.head(n);
  auto y = y_.head(n);
  auto inv_z = inv_z_.head(n);
  inv_z = (H(2, 0) * level.u + H(2, 1) * level.v + H(2, 2)).inverse();
  x = (H(0, 0) * level.u + H(0, 1) * level.v + H(0, 2)) * inv_z;
  y = (H(1, 0) * level.u + H(1, 1) * level.v + H(1, 2)) * inv_z;
  // The image at the warped samples; those whose ±1 px neighbourhood (for the gradient) leaves the image,
  // x ∉ [1, w − 2) × [1, h − 2), or that fall behind the camera are masked.
  const auto x_end = static_cast<float>(image.cols - 2);
  const auto y_end = static_cast<float>(image.rows - 2);
  const std::uint8_t* data = image.ptr<std::uint8_t>();
  const auto stride = static_cast<std::ptrdiff_t>(image.step[0]);
  for (Eigen::Index s = 0; s < n; ++s) {
    if (inv_z(s) > 0.0f && x(s) >= 1.0f && y(s) >= 1.0f && x(s) < x_end && y(s) < y_end) {
      const PixelSample p = sample_inside(data, stride, x(s), y(s));
      value_(s) = p.value;
      image_dx_(s) = p.dx;
      image_dy_(s) = p.dy;
      mask_(s) = 1.0f;
    } else {
      value_(s) = 0.0f;
      image_dx_(s) = 0.0f;
      image_dy_(s) = 0.0f;
      mask_(s) = 0.0f;
    }
  }
}

EsmTracker::LevelRefinement EsmTracker::refine_on_level(const Level& level, const cv::Mat& image, double image_scale,
                                                         const EsmState& start) {
  const Eigen::Matrix3d S = level_from_full(image_scale);
  const auto n = static_cast<Eigen::Index>(level.size());
  const int unknowns = params_.estimate_gain_bias ? 10 : 8;
  // Template corners in normalized coordinates, to measure how far each increment moves the poster.
  std::array<Eigen::Vector3d, 4> corners_norm;
  for (std::size_t c = 0; c < 4; ++c) {
    corners_norm[c] = norm_from_ref_ * ref_corners_[c].homogeneous();
  }
  auto J = jacobian_.topRows(n);
  auto r = residual_.head(n);
  LevelRefinement refinement{start, 0, true};
  EsmState& state = refinement.state;
  for (int iteration = 0; iteration < params_.max_iterations; ++iteration) {
    ++refinement.iterations;
    const Eigen::Matrix3d H = S * state.cur_H_norm;  // normalized template coordinates → level pixels
    sample_current(level, image, H);
    const auto mask = mask_.head(n);
    const auto valid = static_cast<int>(mask.sum());
    if (valid < 2 * unknowns) {
      refinement.finite = false;
      return refinement;
    }
    const float a = static_cast<float>(state.gain);
    const float b = static_cast<float>(state.bias);
    const Eigen::Matrix3f Hf = H.cast<float>();
    const auto x = x_.head(n);
    const auto y = y_.head(n);
    const auto inv_z = inv_z_.head(n);
    const auto Ix = image_dx_.head(n);
    const auto Iy = image_dy_.head(n);
    // ESM: the mean of the current image's gradient, brought into template coordinates by ∂(x, y)/∂(u, v) of
    // the projective warp, and the (illumination-scaled) template's; 0 at masked samples.
    auto gx = gx_.head(n);
    auto gy = gy_.head(n);
    gx = 0.5f * mask * (inv_z * (Ix * (Hf(0, 0) - x * Hf(2, 0)) + Iy * (Hf(1, 0) - y * Hf(2, 0))) + a * level.grad_u);
    gy = 0.5f * mask * (inv_z * (Ix * (Hf(0, 1) - x * Hf(2, 1)) + Iy * (Hf(1, 1) - y * Hf(2, 1))) + a * level.grad_v);
    detail::write_sl3_jacobian(J, gx, gy, level.u, level.v);
    detail::write_gain_bias_columns(J, mask, level.value, params_.estimate_gain_bias);
    r.array() = mask * (value_.head(n) - (a * level.value + b));
    if (params_.robust_cutoff > 0.0) {
      detail::tukey_reweight(J, r, mask_, params_.robust_cutoff, abs_residuals_);
    }
    const detail::NormalEquations equations = detail::normal_equations(J, r);
    Eigen::Matrix<double, 10, 1> step = Eigen::Matrix<double, 10, 1>::Zero();
    step.head(unknowns) = -equations.JtJ.topLeftCorner(unknowns, unknowns).ldlt().solve(equations.Jtr.head(unknowns));
    if (!step.allFinite()) {
      refinement.finite = false;
      return refinement;
    }
    const Eigen::Matrix3d updated = detail::sl3_update(state.cur_H_norm, step.head<8>());
    double largest_move = 0.0;
    for (const Eigen::Vector3d& c : corners_norm) {
      const Eigen::Vector2d before = (H * c).hnormalized();
      const Eigen::Vector2d after = (S * updated * c).hnormalized();
      largest_move = std::max(largest_move, (after - before).norm());
    }
    state.cur_H_norm = updated;
    state.gain += step(8);
    state.bias += step(9);
    if (!std::isfinite(largest_move)) {
      refinement.finite = false;
      return refinement;
    }
    if (largest_move < params_.convergence_px) {
      break;
    }
  }
  return refinement;
}

EsmResult EsmTracker::track(const cv::Mat& current, const Eigen::Matrix3d& cur_H_ref_guess) {
  return track(current, cur_H_ref_guess, params_.pyramid_levels);
}

EsmResult EsmTracker::track(const cv::Mat& current, const Eigen::Matrix3d& cur_H_ref_guess, int image_levels_wanted) {
  require_grey(current, "the current image");
  if (!cur_H_ref_guess.allFinite()) {
    throw InputError("the initial homography has a non-finite entry");
  }
  EsmResult result;
  result.cur_H_ref = cur_H_ref_guess;
  if (!maps_poster_in_front(cur_H_ref_guess, ref_corners_)) {
    return result;  // lost: the guess puts the poster behind the camera (or has the sign of one that does)
  }
  // Which template level meets which image level: the poster's scale in the frame (from the guess) picks the
  // template level whose resolution matches the image's, 2^−offset ≈ scale. A template sharper than the image
  // would make ESM's mean gradient wrong (linear, slow convergence) and oversample the image.
  const int template_levels = static_cast<int>(levels_.size());
  int offset = 0;
  if (params_.match_scale) {
    const auto seen = map_quad(cur_H_ref_guess, ref_corners_);
    const double area_ratio = seen ? std::abs(signed_area(*seen)) / std::abs(signed_area(ref_corners_)) : 1.0;
    if (area_ratio > 0.0 && std::isfinite(area_ratio)) {
      offset = std::clamp(static_cast<int>(std::lround(-0.5 * std::log2(area_ratio))), 0, template_levels - 1);
    }
  }
  // Passes from the coarsest image level down to full resolution, each while its template level exists.
  const int image_levels =
      std::min(std::clamp(image_levels_wanted, 1, params_.pyramid_levels), template_levels - offset);
  cv::buildPyramid(current, pyramid_, image_levels - 1);
  result.template_level = offset;
  Eigen::Matrix3d cur_H_norm = cur_H_ref_guess * ref_from_norm_;
  const auto image_scale = [](int image_level) { return std::ldexp(1.0, -image_level); };
  const auto template_level = [&](int image_level) -> const Level& {
    return levels_[static_cast<std::size_t>(image_level + offset)];
  };

  // Illumination start: match the mean and spread of the warped image to the template's at the coarsest
  // level, so that a large gain change does not masquerade as motion.
  double gain = 1.0;
  double bias = 0.0;
  const int coarsest = image_levels - 1;
  if (params_.estimate_gain_bias) {
    const Statistics start = statistics(template_level(coarsest), pyramid_[static_cast<std::size_t>(coarsest)],
                                        image_scale(coarsest), cur_H_norm);
    if (start.visible > 1 && start.std_template > 0.0 && start.std_warped > 0.0) {
      gain = start.std_warped / start.std_template;
      bias = start.mean_warped - gain * start.mean_template;
    }
  }
  for (int l = coarsest; l >= 0; --l) {
    const LevelRefinement refined = refine_on_level(template_level(l), pyramid_[static_cast<std::size_t>(l)],
                                                    image_scale(l), {cur_H_norm, gain, bias});
    result.iterations += refined.iterations;
    if (!refined.finite) {
      return result;  // lost: the poster left the image, or the problem degenerated
    }
    cur_H_norm = refined.state.cur_H_norm;
    gain = refined.state.gain;
    bias = refined.state.bias;
  }
  Eigen::Matrix3d cur_H_ref = cur_H_norm * norm_from_ref_;
  if (!maps_poster_in_front(cur_H_ref, ref_corners_)) {
    return result;  // lost: converged onto a poster behind the camera, which normalizing by h33 would hide
  }
  cur_H_ref /= cur_H_ref(2, 2);
  result.cur_H_ref = cur_H_ref;
  result.gain = gain;
  result.bias = bias;
  const Statistics health = statistics(template_level(0), pyramid_.front(), 1.0, cur_H_norm);
  result.zncc = health.zncc;
  result.visible_fraction = static_cast<double>(health.visible) / static_cast<double>(template_level(0).size());
  const bool healthy = health.zncc >= params_.min_zncc && result.visible_fraction >= params_.min_visible_fraction &&
                       cur_H_ref.allFinite() && is_plausible_poster_image(cur_H_ref, ref_corners_);
  result.status = healthy ? TrackStatus::tracked : TrackStatus::lost;
  return result;
}

}  // namespace vsnav::vision
