#include "vsnav/vision/far_poster_search.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "vsnav/error.hpp"
#include "vsnav/parameter_checks.hpp"
#include "vsnav/vision/vision_parameters.hpp"

namespace vsnav::vision {
namespace {

constexpr std::string_view kPrefix = "detector.far_search";
// cv::matchTemplate (OpenCV 4.6) correlates through DFTs whose cost jumps with the image size: a 320 × 240
// image costs 6.5 ms against 0.36 ms for 160 × 120 (one core, measured). Tiles of at most this many result
// pixels keep it near linear in the area.
const cv::Size kTile(160, 120);

// ZNCC of `image` and `templ` at every placement, correlated tile by tile.
void correlate(const cv::Mat& image, const cv::Mat& templ, cv::Mat& score) {
  score.create(image.rows - templ.rows + 1, image.cols - templ.cols + 1, CV_32F);
  cv::Mat tile_score;
  for (int y = 0; y < score.rows; y += kTile.height) {
    for (int x = 0; x < score.cols; x += kTile.width) {
      const cv::Rect out(x, y, std::min(kTile.width, score.cols - x), std::min(kTile.height, score.rows - y));
      const cv::Rect in(x, y, out.width + templ.cols - 1, out.height + templ.rows - 1);
      cv::matchTemplate(image(in), templ, tile_score, cv::TM_CCOEFF_NORMED);
      tile_score.copyTo(score(out));
    }
  }
}

// The axis-aligned rectangle inside a roughly fronto-parallel quadrilateral: between the second and third
// of its sorted x and y coordinates, in whole pixels.
cv::Rect inner_box(const Quad& corners) {
  std::array<double, 4> xs{};
  std::array<double, 4> ys{};
  for (std::size_t i = 0; i < 4; ++i) {
    xs[i] = corners[i].x();
    ys[i] = corners[i].y();
  }
  std::sort(xs.begin(), xs.end());
  std::sort(ys.begin(), ys.end());
  const int x0 = static_cast<int>(std::ceil(xs[1]));
  const int y0 = static_cast<int>(std::ceil(ys[1]));
  const int x1 = static_cast<int>(std::floor(xs[2]));
  const int y1 = static_cast<int>(std::floor(ys[2]));
  return {x0, y0, std::max(0, x1 - x0 + 1), std::max(0, y1 - y0 + 1)};
}

}  // namespace

void FarSearchParams::validate() const {
  far_search_parameters().validate(*this, kPrefix);
}

FarPosterSearch::FarPosterSearch(const cv::Mat& reference, const Quad& ref_corners, const FarSearchParams& params)
    : params_(params) {
  params_.validate();
  if (reference.empty() || reference.type() != CV_8UC1) {
    throw InputError("far search: the reference image must be a non-empty 8-bit grey image");
  }
  const cv::Rect box = inner_box(ref_corners) & cv::Rect(0, 0, reference.cols, reference.rows);
  if (box.width < params_.min_width_px || box.height < params_.min_template_px) {
    throw InputError("far search: the poster in the reference image is " + std::to_string(box.width) + " × " +
                     std::to_string(box.height) + " px inside, narrower than detector.far_search.min_width_px = " +
                     format_number(params_.min_width_px));
  }
  ref_box_ = cv::Rect2d(box);
  const cv::Mat poster = reference(box);
  const double height_per_width = static_cast<double>(box.height) / box.width;
  // Templates are shrunk, never enlarged, from the reference: a reference poster narrower than max_width_px
  // gets the widths up to its own.
  const double widest = std::min(params_.max_width_px, static_cast<double>(box.width));
  for (double width = params_.min_width_px; width <= widest * (1.0 + 1e-9); width *= params_.width_step) {
    for (const double compression : params_.compressions) {
      Template t;
      t.level = kLevels - 1;
      while (t.level > 0 && std::min(compression, height_per_width) * width / (1 << t.level) < params_.min_template_px) {
        --t.level;
      }
      const double f = 1 << t.level;
      const int cols = static_cast<int>(std::lround(width * compression / f));
      const int rows = static_cast<int>(std::lround(width * height_per_width / f));
      if (std::min(cols, rows) < params_.min_template_px) {
        continue;
      }
      cv::resize(poster, t.image, cv::Size(cols, rows), 0.0, 0.0, cv::INTER_AREA);
      t.scale_x = f * cols / box.width;
      t.scale_y = f * rows / box.height;
      templates_.push_back(std::move(t));
    }
  }
  if (templates_.empty()) {
    throw InputError("far search: the poster in the reference image (" + std::to_string(box.width) + " × " +
                     std::to_string(box.height) + " px inside) gives no template of at least " +
                     format_number(params_.min_template_px) + " px between detector.far_search.min_width_px and " +
                     "max_width_px");
  }
}

std::vector<FarCandidate> FarPosterSearch::candidates(const cv::Mat& frame) const {
  if (frame.empty() || frame.type() != CV_8UC1) {
    throw InputError("far search: the frame must be a non-empty 8-bit grey image");
  }
  std::array<cv::Mat, kLevels> pyramid;
  pyramid[0] = frame;
  for (int l = 1; l < kLevels; ++l) {
    const cv::Size half(pyramid[l - 1].cols / 2, pyramid[l - 1].rows / 2);
    if (half.width == 0 || half.height == 0) {
      break;  // a frame a few pixels across has no coarser levels (cv::resize asserts on an empty size)
    }
    cv::resize(pyramid[l - 1], pyramid[l], half, 0.0, 0.0, cv::INTER_AREA);
  }
  // Each template's own strongest peaks, each at least half the template away from a stronger one.
  struct Peak {
    FarCandidate candidate;
    Eigen::Vector2d centre;  // [px] full resolution
    double half_width;       // [px] full resolution
  };
  std::vector<Peak> peaks;
  cv::Mat score;
  for (const Template& t : templates_) {
    const cv::Mat& image = pyramid[static_cast<std::size_t>(t.level)];
    if (t.image.cols > image.cols || t.image.rows > image.rows) {
      continue;
    }
    correlate(image, t.image, score);
    const double f = 1 << t.level;
    for (int k = 0; k < params_.max_candidates; ++k) {
      double peak = 0.0;
      cv::Point at;
      cv::minMaxLoc(score, nullptr, &peak, nullptr, &at);
      if (peak < params_.min_score) {
        break;
      }
      // Pixel edges scale, centres sit half a pixel inside them: a reference pixel x maps to the frame
      // pixel s (x + ½ − box_x) + f·left − ½, with `left` the template's left edge at its level.
      Peak p;
      p.candidate.score = peak;
      p.candidate.cur_H_ref << t.scale_x, 0.0, t.scale_x * (0.5 - ref_box_.x) + f * at.x - 0.5,  //
          0.0, t.scale_y, t.scale_y * (0.5 - ref_box_.y) + f * at.y - 0.5,                         //
          0.0, 0.0, 1.0;
      p.centre = Eigen::Vector2d(f * (at.x + 0.5 * t.image.cols), f * (at.y + 0.5 * t.image.rows));
      p.half_width = 0.5 * f * t.image.cols;
      peaks.push_back(p);
      const cv::Rect around(at.x - t.image.cols / 2, at.y - t.image.rows / 2, t.image.cols, t.image.rows);
      score(around & cv::Rect(0, 0, score.cols, score.rows)).setTo(cv::Scalar(-1.0));
    }
  }
  // Across templates: the strongest first, none within half a template of a stronger one (the same poster
  // answers several neighbouring sizes).
  std::stable_sort(peaks.begin(), peaks.end(),
                   [](const Peak& a, const Peak& b) { return a.candidate.score > b.candidate.score; });
  std::vector<FarCandidate> found;
  std::vector<const Peak*> kept;
  for (const Peak& p : peaks) {
    if (static_cast<int>(found.size()) == params_.max_candidates) {
      break;
    }
    const bool apart = std::none_of(kept.begin(), kept.end(), [&](const Peak* q) {
      return (p.centre - q->centre).norm() < std::max(p.half_width, q->half_width);
    });
    if (apart) {
      kept.push_back(&p);
      found.push_back(p.candidate);
    }
  }
  return found;
}

}  // namespace vsnav::vision
