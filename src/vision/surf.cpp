#include "vsnav/vision/surf.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "vsnav/error.hpp"

namespace vsnav::vision {
namespace {

// Sums of boxes on an integral image of an image scaled to [0, 1]; coordinates outside are clamped, so a
// box that sticks out counts only its inside part (the paper's behaviour at the border is unspecified).
class IntegralImage {
 public:
  explicit IntegralImage(const cv::Mat& grey) {
    cv::Mat unit;
    grey.convertTo(unit, CV_64F, 1.0 / 255.0);
    cv::integral(unit, sum_, CV_64F);
    cols_ = grey.cols;
    rows_ = grey.rows;
  }

  int cols() const { return cols_; }
  int rows() const { return rows_; }

  // Sum over the pixels x ∈ [x0, x0 + w), y ∈ [y0, y0 + h).
  double box(int x0, int y0, int w, int h) const {
    const int xa = std::clamp(x0, 0, cols_);
    const int ya = std::clamp(y0, 0, rows_);
    const int xb = std::clamp(x0 + w, 0, cols_);
    const int yb = std::clamp(y0 + h, 0, rows_);
    if (xb <= xa || yb <= ya) {
      return 0.0;
    }
    return sum_.at<double>(yb, xb) - sum_.at<double>(ya, xb) - sum_.at<double>(yb, xa) + sum_.at<double>(ya, xa);
  }

  // Haar wavelet responses of side `size` centred on (x, y): right minus left, bottom minus top.
  double haar_x(int x, int y, int size) const {
    const int h = size / 2;
    return box(x, y - h, h, size) - box(x - h, y - h, h, size);
  }
  double haar_y(int x, int y, int size) const {
    const int h = size / 2;
    return box(x - h, y, size, h) - box(x - h, y - h, size, h);
  }

 private:
  cv::Mat sum_;
  int cols_ = 0;
  int rows_ = 0;
};

// The box-filter second derivatives Dxx, Dyy, Dxy of filter size L (lobe l = L/3) at pixel (x, y),
// normalized by L².
struct HessianTerms {
  double xx = 0.0;
  double yy = 0.0;
  double xy = 0.0;
};

HessianTerms hessian_terms(const IntegralImage& ii, int x, int y, int L) {
  const int l = L / 3;
  const int b = (L - 1) / 2;  // half the filter
  const int w = 2 * l - 1;    // width of the lobes of Dxx / Dyy across their direction
  // Dyy: a (2l − 1) × L box with weight 1 minus 3 × its middle third (weights +1, −2, +1).
  const double dyy = ii.box(x - l + 1, y - b, w, L) - 3.0 * ii.box(x - l + 1, y - l / 2, w, l);
  const double dxx = ii.box(x - b, y - l + 1, L, w) - 3.0 * ii.box(x - l / 2, y - l + 1, l, w);
  // Dxy: four l × l boxes around the centre, one pixel apart: + top-left, + bottom-right, − the others.
  const double dxy = ii.box(x - l, y - l, l, l) + ii.box(x + 1, y + 1, l, l) - ii.box(x + 1, y - l, l, l) -
                     ii.box(x - l, y + 1, l, l);
  const double inverse_area = 1.0 / (static_cast<double>(L) * L);
  return {dxx * inverse_area, dyy * inverse_area, dxy * inverse_area};
}

// The determinant-of-Hessian response, with the paper's 0.9 weight on Dxy.
double hessian_response(const IntegralImage& ii, int x, int y, int L) {
  const HessianTerms h = hessian_terms(ii, x, y, L);
  return h.xx * h.yy - 0.81 * h.xy * h.xy;
}

// One octave's response layers: filter size, sampling step and the responses on that step's grid.
struct Layer {
  int filter = 9;
  int step = 1;
  int cols = 0;
  int rows = 0;
  std::vector<float> response;

  float at(int c, int r) const { return response[static_cast<std::size_t>(r * cols + c)]; }
};

Layer compute_layer(const IntegralImage& ii, int filter, int step) {
  Layer layer;
  layer.filter = filter;
  layer.step = step;
  layer.cols = ii.cols() / step;
  layer.rows = ii.rows() / step;
  layer.response.resize(static_cast<std::size_t>(layer.cols) * static_cast<std::size_t>(layer.rows));
  for (int r = 0; r < layer.rows; ++r) {
    for (int c = 0; c < layer.cols; ++c) {
      layer.response[static_cast<std::size_t>(r * layer.cols + c)] =
          static_cast<float>(hessian_response(ii, c * step, r * step, filter));
    }
  }
  return layer;
}

class SurfFeatures final : public FeatureExtractor {
 public:
  explicit SurfFeatures(const SurfParams& params) : params_(params) { params_.validate(); }

  std::string_view name() const override { return "surf"; }
  DescriptorType descriptor_type() const override { return DescriptorType::float_l2; }

 private:
  Features extract_checked(const cv::Mat& grey, const cv::Mat& mask) override {
    const IntegralImage ii(grey);
    Features features;
    features.type = DescriptorType::float_l2;
    detect(ii, features.keypoints);
    if (!mask.empty()) {
      cv::KeyPointsFilter::runByPixelsMask(features.keypoints, mask);
    }
    if (params_.max_features > 0) {
      cv::KeyPointsFilter::retainBest(features.keypoints, params_.max_features);
    }
    features.descriptors = cv::Mat(static_cast<int>(features.keypoints.size()), 64, CV_32F);
    for (std::size_t i = 0; i < features.keypoints.size(); ++i) {
      cv::KeyPoint& k = features.keypoints[i];
      features.laplacian_sign.push_back(static_cast<std::int8_t>(k.class_id));
      const double s = k.size / 20.0;  // size is the 20s descriptor window
      const double angle = params_.upright ? 0.0 : orientation(ii, k.pt.x, k.pt.y, s);
      k.angle = static_cast<float>(angle * 180.0 / std::numbers::pi);
      describe(ii, k.pt.x, k.pt.y, s, angle, features.descriptors.ptr<float>(static_cast<int>(i)));
    }
    return features;
  }

  void detect(const IntegralImage& ii, std::vector<cv::KeyPoint>& keypoints) const {
    for (int octave = 0; octave < params_.octaves; ++octave) {
      const int step = 1 << octave;
      const int base = 3 * ((1 << (octave + 1)) + 1);  // 9, 15, 27, 51, 99: the first filter of each octave
      const int increment = 6 << octave;               // 6, 12, 24, 48, 96
      std::array<Layer, 4> layers;
      for (int i = 0; i < 4; ++i) {
        layers[static_cast<std::size_t>(i)] = compute_layer(ii, base + i * increment, step);
      }
      for (int i = 1; i <= 2; ++i) {
        find_maxima(ii, layers[static_cast<std::size_t>(i - 1)], layers[static_cast<std::size_t>(i)],
                    layers[static_cast<std::size_t>(i + 1)], keypoints, octave);
      }
    }
  }

  void find_maxima(const IntegralImage& ii, const Layer& below, const Layer& middle, const Layer& above, std::vector<cv::KeyPoint>& keypoints,
                   int octave) const {
    // Stay clear of where the largest filter of the triple leaves the image.
    const int border = (above.filter / 2) / middle.step + 1;
    for (int r = border; r < middle.rows - border; ++r) {
      for (int c = border; c < middle.cols - border; ++c) {
        const float v = middle.at(c, r);
        if (v < params_.hessian_threshold) {
          continue;
        }
        bool is_max = true;
        for (int dr = -1; dr <= 1 && is_max; ++dr) {
          for (int dc = -1; dc <= 1 && is_max; ++dc) {
            if (below.at(c + dc, r + dr) >= v || above.at(c + dc, r + dr) >= v ||
                ((dr != 0 || dc != 0) && middle.at(c + dc, r + dr) >= v)) {
              is_max = false;
            }
          }
        }
        if (!is_max) {
          continue;
        }
        // Quadratic fit of the response around the maximum in (x, y, scale) (Brown & Lowe).
        const auto D = [&](const Layer& layer, int dc, int dr) { return static_cast<double>(layer.at(c + dc, r + dr)); };
        const Eigen::Vector3d gradient(0.5 * (D(middle, 1, 0) - D(middle, -1, 0)), 0.5 * (D(middle, 0, 1) - D(middle, 0, -1)),
                                       0.5 * (D(above, 0, 0) - D(below, 0, 0)));
        Eigen::Matrix3d hessian;
        const double v2 = 2.0 * v;
        hessian(0, 0) = D(middle, 1, 0) + D(middle, -1, 0) - v2;
        hessian(1, 1) = D(middle, 0, 1) + D(middle, 0, -1) - v2;
        hessian(2, 2) = D(above, 0, 0) + D(below, 0, 0) - v2;
        hessian(0, 1) = hessian(1, 0) = 0.25 * (D(middle, 1, 1) - D(middle, -1, 1) - D(middle, 1, -1) + D(middle, -1, -1));
        hessian(0, 2) = hessian(2, 0) = 0.25 * (D(above, 1, 0) - D(above, -1, 0) - D(below, 1, 0) + D(below, -1, 0));
        hessian(1, 2) = hessian(2, 1) = 0.25 * (D(above, 0, 1) - D(above, 0, -1) - D(below, 0, 1) + D(below, 0, -1));
        const Eigen::Vector3d offset = -hessian.fullPivLu().solve(gradient);
        if (!offset.allFinite() || offset.cwiseAbs().maxCoeff() >= 0.5) {
          continue;  // the extremum lies nearer another sample: that one is (or is not) the maximum
        }
        const double x = (c + offset.x()) * middle.step;
        const double y = (r + offset.y()) * middle.step;
        const double filter = middle.filter + offset.z() * (above.filter - middle.filter);
        const double s = 1.2 * filter / 9.0;
        // The sign of the Laplacian (trace of the Hessian) rides in class_id, as in the paper's implementation.
        const HessianTerms h = hessian_terms(ii, c * middle.step, r * middle.step, middle.filter);
        keypoints.emplace_back(cv::Point2f(static_cast<float>(x), static_cast<float>(y)), static_cast<float>(20.0 * s), -1.0f,
                               v, octave, h.xx + h.yy >= 0.0 ? 1 : -1);
      }
    }
  }

  static double orientation(const IntegralImage& ii, double x, double y, double s) {
    // Haar responses (side 4s) at the points of a disc of radius 6s sampled every s, Gaussian σ = 2s.
    struct Response {
      double angle, dx, dy;
    };
    std::vector<Response> responses;
    const int haar = std::max(2, 2 * static_cast<int>(std::lround(2.0 * s)));
    for (int i = -6; i <= 6; ++i) {
      for (int j = -6; j <= 6; ++j) {
        if (i * i + j * j > 36) {
          continue;
        }
        const int px = static_cast<int>(std::lround(x + i * s));
        const int py = static_cast<int>(std::lround(y + j * s));
        const double weight = std::exp(-(i * i + j * j) / (2.0 * 4.0));  // σ = 2s in units of s
        const double dx = weight * ii.haar_x(px, py, haar);
        const double dy = weight * ii.haar_y(px, py, haar);
        responses.push_back({std::atan2(dy, dx), dx, dy});
      }
    }
    // The sliding window of π/3 whose summed response is longest.
    double best_length = -1.0;
    double best_angle = 0.0;
    constexpr double window = std::numbers::pi / 3.0;
    for (double start = -std::numbers::pi; start < std::numbers::pi; start += 0.15) {
      double sx = 0.0;
      double sy = 0.0;
      for (const Response& r : responses) {
        double d = r.angle - start;
        while (d < 0) {
          d += 2 * std::numbers::pi;
        }
        if (d < window) {
          sx += r.dx;
          sy += r.dy;
        }
      }
      const double length = sx * sx + sy * sy;
      if (length > best_length) {
        best_length = length;
        best_angle = std::atan2(sy, sx);
      }
    }
    return best_angle;
  }

  static void describe(const IntegralImage& ii, double x, double y, double s, double angle, float* out) {
    const double co = std::cos(angle);
    const double si = std::sin(angle);
    const int haar = std::max(2, 2 * static_cast<int>(std::lround(s)));  // 2s
    std::array<double, 64> d{};
    // 20 × 20 samples spaced s over the oriented window; sample (u, v) in window units from its centre.
    for (int v = 0; v < 20; ++v) {
      for (int u = 0; u < 20; ++u) {
        const double wu = (u - 9.5) * s;
        const double wv = (v - 9.5) * s;
        const int px = static_cast<int>(std::lround(x + co * wu - si * wv));
        const int py = static_cast<int>(std::lround(y + si * wu + co * wv));
        const double rx = ii.haar_x(px, py, haar);
        const double ry = ii.haar_y(px, py, haar);
        // Into the keypoint's frame: along (co, si) and across it.
        const double along = co * rx + si * ry;
        const double across = -si * rx + co * ry;
        const double g = std::exp(-((u - 9.5) * (u - 9.5) + (v - 9.5) * (v - 9.5)) / (2.0 * 3.3 * 3.3));  // σ = 3.3s
        const std::size_t cell = static_cast<std::size_t>((v / 5) * 4 + (u / 5)) * 4;
        d[cell + 0] += g * along;
        d[cell + 1] += g * across;
        d[cell + 2] += g * std::abs(along);
        d[cell + 3] += g * std::abs(across);
      }
    }
    double norm = 0.0;
    for (const double value : d) {
      norm += value * value;
    }
    norm = norm > 0.0 ? 1.0 / std::sqrt(norm) : 0.0;
    for (std::size_t i = 0; i < 64; ++i) {
      out[i] = static_cast<float>(d[i] * norm);
    }
  }

  SurfParams params_;
};

}  // namespace

void SurfParams::validate() const {
  if (!(hessian_threshold > 0.0) || !std::isfinite(hessian_threshold)) {
    throw ConfigError("surf.hessian_threshold", "must be a finite value > 0 (got " + std::to_string(hessian_threshold) + ")");
  }
  if (octaves < 1 || octaves > 5) {
    throw ConfigError("surf.octaves", "must lie in 1 … 5 (got " + std::to_string(octaves) + ")");
  }
  if (max_features < 0) {
    throw ConfigError("surf.max_features", "must be ≥ 0 (got " + std::to_string(max_features) + ")");
  }
}

std::unique_ptr<FeatureExtractor> make_surf_features(const SurfParams& params) {
  return std::make_unique<SurfFeatures>(params);
}

}  // namespace vsnav::vision
