#include "vsnav/sim/pixel_noise.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::sim {

namespace {

constexpr int kQuantileBits = 16;
constexpr int kQuantiles = 1 << kQuantileBits;

// Φ⁻¹((i + ½) / 2^16) for i = 0 … 2^16 − 1, scaled to unit variance. Newton's method on Φ from the previous
// quantile: Φ is concave above the median, so the iterates climb to each root without overshooting.
std::vector<float> make_standard_normal_quantiles() {
  std::vector<double> quantiles(kQuantiles);
  const double inverse_sqrt_two = 1.0 / std::sqrt(2.0);
  const double inverse_sqrt_two_pi = 1.0 / std::sqrt(2.0 * geometry::pi);
  double x = 0.0;
  for (int i = kQuantiles / 2; i < kQuantiles; ++i) {
    const double p = (i + 0.5) / kQuantiles;
    for (int iteration = 0; iteration < 8; ++iteration) {
      const double cdf = 0.5 * std::erfc(-x * inverse_sqrt_two);
      const double pdf = inverse_sqrt_two_pi * std::exp(-0.5 * x * x);
      x -= (cdf - p) / pdf;
    }
    quantiles[i] = x;
    quantiles[kQuantiles - 1 - i] = -x;  // symmetric: the mean is exactly 0
  }
  double variance = 0.0;
  for (const double q : quantiles) {
    variance += q * q;
  }
  variance /= kQuantiles;
  const double scale = 1.0 / std::sqrt(variance);
  std::vector<float> table(kQuantiles);
  std::transform(quantiles.begin(), quantiles.end(), table.begin(),
                 [scale](double q) { return static_cast<float>(q * scale); });
  return table;
}

const std::vector<float>& standard_normal_quantiles() {
  static const std::vector<float> table = make_standard_normal_quantiles();
  return table;
}

// SplitMix64 (Steele, Lea & Flood 2014): 64 well-mixed bits per step from a counter, enough for four pixels.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

 private:
  std::uint64_t state_;
};

}  // namespace

void scale_and_add_gaussian_noise(cv::Mat& image, double gain, double sigma, std::uint64_t seed) {
  if (image.type() != CV_8UC1) {
    throw InputError("scale_and_add_gaussian_noise: the image must be 8-bit grey");
  }
  if (!(gain >= 0.0 && std::isfinite(gain)) || !(sigma >= 0.0 && std::isfinite(sigma))) {
    throw InputError("scale_and_add_gaussian_noise: gain and sigma must be finite and ≥ 0 (got gain " +
                     std::to_string(gain) + ", sigma " + std::to_string(sigma) + ")");
  }
  const float* quantiles = standard_normal_quantiles().data();
  const auto gain_f = static_cast<float>(gain);
  const auto sigma_f = static_cast<float>(sigma);
  SplitMix64 stream(seed);
  const int cols = image.cols;
  // Per row: the deviates first (table lookups, four per draw), then the arithmetic and rounding in a loop
  // of its own, which the compiler vectorizes.
  std::vector<float> deviates(static_cast<std::size_t>(cols) + 3);
  for (int v = 0; v < image.rows; ++v) {
    for (int u = 0; u < cols; u += 4) {
      const std::uint64_t bits = stream.next();
      deviates[u] = quantiles[bits & (kQuantiles - 1)];
      deviates[u + 1] = quantiles[(bits >> kQuantileBits) & (kQuantiles - 1)];
      deviates[u + 2] = quantiles[(bits >> (2 * kQuantileBits)) & (kQuantiles - 1)];
      deviates[u + 3] = quantiles[bits >> (3 * kQuantileBits)];
    }
    std::uint8_t* row = image.ptr<std::uint8_t>(v);
    for (int u = 0; u < cols; ++u) {
      const float value = gain_f * row[u] + sigma_f * deviates[u] + 0.5f;
      row[u] = static_cast<std::uint8_t>(static_cast<int>(std::min(std::max(value, 0.0f), 255.0f)));
    }
  }
}

}  // namespace vsnav::sim
