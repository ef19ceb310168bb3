#include "vsnav/vision/synthetic_views.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "vsnav/error.hpp"

namespace vsnav::vision {

// A poster-like texture: a soft gradient, blobs, boxes and strokes of random grey levels at several sizes,
// lightly smoothed. Corners (boxes) and blobs (disks) so that every detector finds something.
cv::Mat procedural_poster(int width, int height, std::uint64_t seed) {
  if (width < 16 || height < 16) {
    throw InputError("procedural_poster: the poster must be at least 16 × 16 px");
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  cv::Mat poster(height, width, CV_8UC1);
  const double gx = unit(rng) * 60.0 - 30.0;
  const double gy = unit(rng) * 60.0 - 30.0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      poster.at<std::uint8_t>(y, x) = cv::saturate_cast<std::uint8_t>(128.0 + gx * x / width + gy * y / height);
    }
  }
  const int shapes = std::max(40, width * height / 900);
  for (int s = 0; s < shapes; ++s) {
    // Each draw in a statement of its own: the order in which a call's arguments are evaluated is the compiler's,
    // and the posters must have the same pixels from every compiler. The order is the one gcc took (last argument
    // first), in which the posters were drawn before.
    const double centre_y = unit(rng);
    const double centre_x = unit(rng);
    const cv::Point centre(static_cast<int>(centre_x * width), static_cast<int>(centre_y * height));
    const double size = std::pow(2.0, 1.5 + unit(rng) * 4.0);  // 3 … 45 px
    const cv::Scalar grey(std::floor(unit(rng) * 256.0));
    switch (static_cast<int>(unit(rng) * 3.0)) {
      case 0:
        cv::circle(poster, centre, static_cast<int>(size / 2), grey, cv::FILLED, cv::LINE_AA);
        break;
      case 1: {
        const double angle = unit(rng) * 180.0;  // [deg]
        const double aspect = 0.4 + unit(rng);
        const cv::RotatedRect box(centre, cv::Size2f(static_cast<float>(size), static_cast<float>(size * aspect)),
                                  static_cast<float>(angle));
        std::array<cv::Point2f, 4> p;
        box.points(p.data());
        std::array<cv::Point, 4> q;
        for (std::size_t i = 0; i < 4; ++i) {
          q[i] = p[i];
        }
        cv::fillConvexPoly(poster, q.data(), 4, grey, cv::LINE_AA);
        break;
      }
      default: {
        const double dy = unit(rng) - 0.5;
        const double dx = unit(rng) - 0.5;
        const cv::Point end(centre.x + static_cast<int>(dx * 4 * size), centre.y + static_cast<int>(dy * 4 * size));
        cv::line(poster, centre, end, grey, std::max(1, static_cast<int>(size / 8)), cv::LINE_AA);
      }
    }
  }
  cv::GaussianBlur(poster, poster, cv::Size(0, 0), 0.8);
  return poster;
}

// The view of `poster` through cur_H_poster (poster pixels → image pixels) on a width × height image over a
// textured background, supersampled 2×, plus Gaussian noise of σ `noise` grey levels.
cv::Mat render_view(const cv::Mat& poster, const Eigen::Matrix3d& cur_H_poster, int width, int height,
                           double noise, std::uint64_t seed) {
  // Supersampled pixel centres: x_big = 2 x + ½ … so that resizing by area averages 2×2 blocks back onto x.
  Eigen::Matrix3d up;
  up << 2.0, 0.0, 0.5, 0.0, 2.0, 0.5, 0.0, 0.0, 1.0;
  static const cv::Mat background_texture = procedural_poster(2 * 640, 2 * 480, 99);
  cv::Mat big;
  cv::resize(background_texture, big, cv::Size(2 * width, 2 * height));
  big = big * 0.6 + 40.0;  // dimmer than the poster, but textured
  cv::Mat H;
  cv::eigen2cv(Eigen::Matrix3d(up * cur_H_poster), H);
  cv::warpPerspective(poster, big, H, big.size(), cv::INTER_LINEAR, cv::BORDER_TRANSPARENT);
  cv::Mat view;
  cv::resize(big, view, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  if (noise > 0.0) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> gaussian(0.0, noise);
    for (int y = 0; y < view.rows; ++y) {
      auto* row = view.ptr<std::uint8_t>(y);
      for (int x = 0; x < view.cols; ++x) {
        row[x] = cv::saturate_cast<std::uint8_t>(row[x] + gaussian(rng));
      }
    }
  }
  return view;
}

// The poster's corners (pixel centres of its corner pixels) mapped by cur_H_poster.
Quad poster_corners_in_view(const cv::Mat& poster, const Eigen::Matrix3d& cur_H_poster) {
  const std::array<Eigen::Vector2d, 4> corners{Eigen::Vector2d(0, 0), Eigen::Vector2d(poster.cols - 1, 0),
                                               Eigen::Vector2d(poster.cols - 1, poster.rows - 1),
                                               Eigen::Vector2d(0, poster.rows - 1)};
  Quad mapped;
  for (std::size_t i = 0; i < 4; ++i) {
    mapped[i] = (cur_H_poster * corners[i].homogeneous()).hnormalized();
  }
  return mapped;
}

}  // namespace vsnav::vision
