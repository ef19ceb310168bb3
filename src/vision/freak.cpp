#include "vsnav/vision/freak.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <numbers>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "vsnav/vision/synthetic_views.hpp"

namespace vsnav::vision {
namespace {

constexpr int kPairs = kFreakFields * (kFreakFields - 1) / 2;  // 903
constexpr int kSelected = 8 * kFreakBytes;                     // 512

struct Field {
  double x, y;   // position in units of the keypoint's pattern radius
  double sigma;  // smoothing half-width, same units
};

// Radii 1, 0.63, 0.40, … (ratio 0.63: neighbouring rings' fields overlap, as in the retina), centre at 0.
const std::array<Field, kFreakFields>& fields() {
  static const auto pattern = [] {
    std::array<Field, kFreakFields> f{};
    int k = 0;
    for (int ring = 0; ring < 7; ++ring) {
      const double radius = std::pow(0.63, ring);
      const double offset = (ring % 2) * std::numbers::pi / 6.0;
      for (int i = 0; i < 6; ++i) {
        const double a = offset + i * std::numbers::pi / 3.0;
        f[static_cast<std::size_t>(k++)] = {radius * std::cos(a), radius * std::sin(a), 0.4 * radius};
      }
    }
    f[42] = {0.0, 0.0, 0.4 * std::pow(0.63, 6)};
    return f;
  }();
  return pattern;
}

// Pairs of fields symmetric about the centre (opposite points of the outer four rings; rings 0 and 2, 1 and 3
// share their angular offset): the gradient pairs of the orientation estimate.
const std::vector<std::pair<int, int>>& orientation_pairs() {
  static const auto pairs = [] {
    std::vector<std::pair<int, int>> p;
    for (int a = 0; a < 4; ++a) {
      for (int b = a; b < 4; b += 2) {
        for (int i = 0; i < 6; ++i) {
          const int j = (i + 3) % 6;
          if (a == b && j < i) {
            continue;
          }
          p.emplace_back(6 * a + i, 6 * b + j);
        }
      }
    }
    return p;
  }();
  return pairs;
}

std::array<std::pair<int, int>, kPairs> all_pairs() {
  std::array<std::pair<int, int>, kPairs> p{};
  int k = 0;
  for (int i = 0; i < kFreakFields; ++i) {
    for (int j = i + 1; j < kFreakFields; ++j) {
      p[static_cast<std::size_t>(k++)] = {i, j};
    }
  }
  return p;
}

// Smoothed intensities of the 43 fields of a keypoint at (x, y), pattern radius `radius` [px], turned by
// `angle` [rad]: box means on the integral image. Nothing when the pattern leaves the image.
bool sample_fields(const cv::Mat& integral, double x, double y, double radius, double angle,
                   std::array<float, kFreakFields>& out) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  const int cols = integral.cols - 1;
  const int rows = integral.rows - 1;
  for (std::size_t k = 0; k < fields().size(); ++k) {
    const Field& f = fields()[k];
    const double px = x + radius * (c * f.x - s * f.y);
    const double py = y + radius * (s * f.x + c * f.y);
    const int half = std::max(0, static_cast<int>(std::lround(radius * f.sigma)));
    const int x0 = static_cast<int>(std::lround(px)) - half;
    const int y0 = static_cast<int>(std::lround(py)) - half;
    const int x1 = x0 + 2 * half + 1;
    const int y1 = y0 + 2 * half + 1;
    if (x0 < 0 || y0 < 0 || x1 > cols || y1 > rows) {
      return false;
    }
    const double sum = integral.at<double>(y1, x1) - integral.at<double>(y0, x1) - integral.at<double>(y1, x0) +
                       integral.at<double>(y0, x0);
    out[k] = static_cast<float>(sum / ((x1 - x0) * (y1 - y0)));
  }
  return true;
}

double orientation(const std::array<float, kFreakFields>& I) {
  double ox = 0.0;
  double oy = 0.0;
  for (const auto& [i, j] : orientation_pairs()) {
    const Field& a = fields()[static_cast<std::size_t>(i)];
    const Field& b = fields()[static_cast<std::size_t>(j)];
    const double dx = a.x - b.x;
    const double dy = a.y - b.y;
    const double norm = std::hypot(dx, dy);
    const double d = I[static_cast<std::size_t>(i)] - I[static_cast<std::size_t>(j)];
    ox += d * dx / norm;
    oy += d * dy / norm;
  }
  return std::atan2(oy, ox);
}

// Pattern radius [px] of a BRISK keypoint: the outer ring at 1.25 times its size. The paper leaves the pattern's
// scale to the implementation; this one was chosen by the matching score of a rotated, scaled poster view
// (correct matches: 57 % with the ring at half the size, 85 % at one size, 86–90 % at 1.25, no better beyond).
double pattern_radius(const cv::KeyPoint& k) { return 1.25 * k.size; }

// The learning procedure of the paper, on keypoints of procedural posters.
std::array<std::pair<int, int>, kSelected> learn_pairs() {
  const auto candidates = all_pairs();
  const cv::Ptr<cv::BRISK> detector = cv::BRISK::create();
  std::vector<std::array<float, kFreakFields>> samples;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const cv::Mat poster = procedural_poster(640, 480, 1000 + seed);
    std::vector<cv::KeyPoint> keypoints;
    detector->detect(poster, keypoints);
    cv::Mat integral;
    cv::integral(poster, integral, CV_64F);
    for (const cv::KeyPoint& k : keypoints) {
      std::array<float, kFreakFields> I{};
      if (sample_fields(integral, k.pt.x, k.pt.y, pattern_radius(k), 0.0, I) &&
          sample_fields(integral, k.pt.x, k.pt.y, pattern_radius(k), orientation(I), I)) {
        samples.push_back(I);
      }
    }
  }
  // Bit columns of the training matrix, packed for popcounts.
  const std::size_t n = samples.size();
  const std::size_t words = (n + 63) / 64;
  std::vector<std::vector<std::uint64_t>> columns(kPairs, std::vector<std::uint64_t>(words, 0));
  std::vector<double> mean(kPairs, 0.0);
  for (int p = 0; p < kPairs; ++p) {
    const auto [i, j] = candidates[static_cast<std::size_t>(p)];
    int ones = 0;
    for (std::size_t s = 0; s < n; ++s) {
      if (samples[s][static_cast<std::size_t>(i)] > samples[s][static_cast<std::size_t>(j)]) {
        columns[static_cast<std::size_t>(p)][s / 64] |= std::uint64_t{1} << (s % 64);
        ++ones;
      }
    }
    mean[static_cast<std::size_t>(p)] = n > 0 ? static_cast<double>(ones) / static_cast<double>(n) : 0.5;
  }
  std::vector<int> order(kPairs);
  for (int p = 0; p < kPairs; ++p) {
    order[static_cast<std::size_t>(p)] = p;
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return std::abs(mean[static_cast<std::size_t>(a)] - 0.5) < std::abs(mean[static_cast<std::size_t>(b)] - 0.5);
  });
  const auto correlation = [&](int a, int b) {
    const auto& ca = columns[static_cast<std::size_t>(a)];
    const auto& cb = columns[static_cast<std::size_t>(b)];
    double both = 0.0;
    for (std::size_t w = 0; w < words; ++w) {
      both += std::popcount(ca[w] & cb[w]);
    }
    const double ma = mean[static_cast<std::size_t>(a)];
    const double mb = mean[static_cast<std::size_t>(b)];
    const double covariance = both / static_cast<double>(n) - ma * mb;
    const double spread = std::sqrt(ma * (1 - ma) * mb * (1 - mb));
    return spread > 0.0 ? std::abs(covariance / spread) : 1.0;
  };
  std::vector<int> chosen;
  for (double threshold = 0.2; chosen.size() < kSelected && threshold <= 1.01; threshold += 0.1) {
    for (const int p : order) {
      if (chosen.size() >= kSelected || std::find(chosen.begin(), chosen.end(), p) != chosen.end()) {
        continue;
      }
      if (std::all_of(chosen.begin(), chosen.end(), [&](int q) { return correlation(p, q) < threshold; })) {
        chosen.push_back(p);
      }
    }
  }
  std::array<std::pair<int, int>, kSelected> selected{};
  for (std::size_t k = 0; k < kSelected; ++k) {
    selected[k] = candidates[static_cast<std::size_t>(chosen[k])];
  }
  return selected;
}

const std::array<std::pair<int, int>, kSelected>& descriptor_pairs() {
  static const auto pairs = learn_pairs();
  return pairs;
}

class FreakFeatures final : public FeatureExtractor {
 public:
  explicit FreakFeatures(int max_features) : max_features_(max_features) {}

  std::string_view name() const override { return "freak"; }
  DescriptorType descriptor_type() const override { return DescriptorType::binary_hamming; }

 private:
  Features extract_checked(const cv::Mat& grey, const cv::Mat& mask) override {
    std::vector<cv::KeyPoint> detected;
    detector_->detect(grey, detected, mask);
    if (max_features_ > 0) {
      cv::KeyPointsFilter::retainBest(detected, max_features_);
    }
    cv::Mat integral;
    cv::integral(grey, integral, CV_64F);
    const auto& pairs = descriptor_pairs();
    Features features;
    features.type = DescriptorType::binary_hamming;
    std::vector<std::array<std::uint8_t, kFreakBytes>> rows;
    for (cv::KeyPoint k : detected) {
      std::array<float, kFreakFields> I{};
      if (!sample_fields(integral, k.pt.x, k.pt.y, pattern_radius(k), 0.0, I)) {
        continue;
      }
      const double angle = orientation(I);
      if (!sample_fields(integral, k.pt.x, k.pt.y, pattern_radius(k), angle, I)) {
        continue;
      }
      std::array<std::uint8_t, kFreakBytes> bits{};
      for (std::size_t p = 0; p < pairs.size(); ++p) {
        if (I[static_cast<std::size_t>(pairs[p].first)] > I[static_cast<std::size_t>(pairs[p].second)]) {
          bits[p / 8] = static_cast<std::uint8_t>(bits[p / 8] | (1u << (p % 8)));
        }
      }
      k.angle = static_cast<float>(angle * 180.0 / std::numbers::pi);
      features.keypoints.push_back(k);
      rows.push_back(bits);
    }
    features.descriptors = cv::Mat(static_cast<int>(rows.size()), kFreakBytes, CV_8U);
    for (std::size_t r = 0; r < rows.size(); ++r) {
      std::copy(rows[r].begin(), rows[r].end(), features.descriptors.ptr<std::uint8_t>(static_cast<int>(r)));
    }
    return features;
  }

  int max_features_;
  cv::Ptr<cv::BRISK> detector_ = cv::BRISK::create();
};

}  // namespace

std::unique_ptr<FeatureExtractor> make_freak_features(int max_features) {
  return std::make_unique<FreakFeatures>(max_features);
}

}  // namespace vsnav::vision
