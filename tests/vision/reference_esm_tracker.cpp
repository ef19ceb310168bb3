#include "vision/reference_esm_tracker.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "vsnav/error.hpp"

namespace vsnav::testutil {

namespace {

using Vector10d = Eigen::Matrix<double, 10, 1>;
using Matrix10d = Eigen::Matrix<double, 10, 10>;

// exp of a 3 × 3 matrix by scaling and squaring of its Taylor series (the updates are small: a few terms).
Eigen::Matrix3d matrix_exp(const Eigen::Matrix3d& a) {
  const double norm = a.lpNorm<Eigen::Infinity>();
  const int squarings = norm > 0.5 ? static_cast<int>(std::ceil(std::log2(norm / 0.5))) : 0;
  const Eigen::Matrix3d scaled = a / std::pow(2.0, squarings);
  Eigen::Matrix3d term = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d sum = Eigen::Matrix3d::Identity();
  for (int k = 1; k <= 12; ++k) {
    term = term * scaled / static_cast<double>(k);
    sum += term;
  }
  for (int k = 0; k < squarings; ++k) {
    sum = sum * sum;
  }
  return sum;
}

// A(x) = Σ xᵢ Aᵢ over the sl(3) basis of Benhimane & Malis (2004), eq. 9.
Eigen::Matrix3d sl3(const Eigen::Matrix<double, 8, 1>& x) {
  Eigen::Matrix3d a;
  a << x(4), x(2), x(0),  //
      x(3), -x(4) - x(5), x(1),  //
      x(6), x(7), x(5);
  return a;
}

// ∂w(exp(A(x)) p)/∂x at x = 0 for the point p = (u, v): row 0 the u-motion, row 1 the v-motion.
Eigen::Matrix<double, 2, 8> warp_jacobian(double u, double v) {
  Eigen::Matrix<double, 2, 8> j;
  j << 1, 0, v, 0, u, -u, -u * u, -u * v,  //
      0, 1, 0, u, -v, -2 * v, -u * v, -v * v;
  return j;
}

cv::Mat central_difference(const cv::Mat& image, int dx, int dy) {
  cv::Mat gradient;
  cv::Sobel(image, gradient, CV_32F, dx, dy, 1, 0.5, 0.0, cv::BORDER_REPLICATE);  // [−½ 0 ½]
  return gradient;
}

Eigen::Vector2d apply(const Eigen::Matrix3d& h, const Eigen::Vector2d& p) { return (h * p.homogeneous()).hnormalized(); }

}  // namespace

ReferenceEsmTracker::ReferenceEsmTracker(const cv::Mat& reference, const vision::Quad& ref_corners,
                                         const vision::EsmParams& params)
    : params_(params), ref_corners_(ref_corners) {
  if (reference.empty() || reference.type() != CV_8UC1) {
    throw InputError("ReferenceEsmTracker: the reference must be an 8-bit grey image");
  }
  reference.convertTo(template_, CV_32F);
  grad_u_ = central_difference(template_, 1, 0);
  grad_v_ = central_difference(template_, 0, 1);
  Eigen::Vector2d low = ref_corners[0];
  Eigen::Vector2d high = ref_corners[0];
  std::vector<cv::Point2f> polygon;
  for (const Eigen::Vector2d& c : ref_corners) {
    low = low.cwiseMin(c);
    high = high.cwiseMax(c);
    polygon.emplace_back(static_cast<float>(c.x()), static_cast<float>(c.y()));
  }
  // Normalized coordinates: the poster's bounding box on [−1, 1], so that the 8 parameters are of one scale.
  norm_unit_px_ = 0.5 * (high - low).maxCoeff();
  const Eigen::Vector2d centre = 0.5 * (low + high);
  ref_T_norm_ << norm_unit_px_, 0, centre.x(), 0, norm_unit_px_, centre.y(), 0, 0, 1;
  const int step = params_.sampling_step;
  for (int v = 1; v < template_.rows - 1; v += step) {
    for (int u = 1; u < template_.cols - 1; u += step) {
      if (cv::pointPolygonTest(polygon, cv::Point2f(static_cast<float>(u), static_cast<float>(v)), true) >= 1.0) {
        samples_.emplace_back(u, v);
      }
    }
  }
  if (samples_.size() < 64) {
    throw InputError("ReferenceEsmTracker: the poster covers fewer than 64 samples of the reference");
  }
}

vision::EsmResult ReferenceEsmTracker::track(const cv::Mat& current, const Eigen::Matrix3d& cur_H_ref_guess) const {
  if (current.empty() || current.type() != CV_8UC1) {
    throw InputError("ReferenceEsmTracker: the current image must be 8-bit grey");
  }
  cv::Mat image;
  current.convertTo(image, CV_32F);
  const Eigen::Matrix3d norm_T_ref = ref_T_norm_.inverse();
  const int parameters = params_.estimate_gain_bias ? 10 : 8;
  Eigen::Matrix3d cur_H_norm = cur_H_ref_guess * ref_T_norm_;
  double gain = 1.0;
  double bias = 0.0;
  vision::EsmResult result;
  cv::Mat warped;
  std::size_t valid = 0;
  // W(p) = I(H p) over the reference frame, NaN where H p falls outside the image.
  const auto warp = [&] {
    const Eigen::Matrix3d h = cur_H_norm * norm_T_ref;
    cv::Mat m(3, 3, CV_64F);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        m.at<double>(r, c) = h(r, c);
      }
    }
    cv::warpPerspective(image, warped, m, template_.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                        cv::BORDER_CONSTANT, cv::Scalar(std::numeric_limits<double>::quiet_NaN()));
  };
  bool finite = true;
  for (int iteration = 0; iteration < params_.max_iterations; ++iteration) {
    warp();
    const cv::Mat warped_u = central_difference(warped, 1, 0);
    const cv::Mat warped_v = central_difference(warped, 0, 1);
    Matrix10d normal = Matrix10d::Zero();
    Vector10d gradient = Vector10d::Zero();
    valid = 0;
    for (const cv::Point& p : samples_) {
      const double w = warped.at<float>(p);
      const double wu = warped_u.at<float>(p);
      const double wv = warped_v.at<float>(p);
      if (!std::isfinite(w) || !std::isfinite(wu) || !std::isfinite(wv)) {
        continue;
      }
      ++valid;
      const double t = template_.at<float>(p);
      const Eigen::Vector2d pn = apply(norm_T_ref, Eigen::Vector2d(static_cast<double>(p.x), static_cast<double>(p.y)));
      // The ESM Jacobian: the mean of the warped image's and the (illumination-corrected) template's gradients,
      // in normalized coordinates (eq. 17 of the paper).
      const Eigen::RowVector2d mean_gradient =
          0.5 * norm_unit_px_ *
          Eigen::RowVector2d(wu + gain * grad_u_.at<float>(p), wv + gain * grad_v_.at<float>(p));
      Vector10d row = Vector10d::Zero();
      row.head<8>() = (mean_gradient * warp_jacobian(pn.x(), pn.y())).transpose();
      row(8) = -t;
      row(9) = -1.0;
      const double residual = w - (gain * t + bias);
      normal.topLeftCorner(parameters, parameters) += row.head(parameters) * row.head(parameters).transpose();
      gradient.head(parameters) += row.head(parameters) * residual;
    }
    if (valid < samples_.size() / 4) {
      break;
    }
    const Eigen::VectorXd step =
        -normal.topLeftCorner(parameters, parameters).ldlt().solve(gradient.head(parameters));
    if (!step.allFinite()) {
      finite = false;
      break;
    }
    const Eigen::Matrix3d before = cur_H_norm * norm_T_ref;
    cur_H_norm = cur_H_norm * matrix_exp(sl3(step.head<8>()));
    if (params_.estimate_gain_bias) {
      gain += step(8);
      bias += step(9);
    }
    ++result.iterations;
    const Eigen::Matrix3d after = cur_H_norm * norm_T_ref;
    double moved = 0.0;
    for (const Eigen::Vector2d& c : ref_corners_) {
      moved = std::max(moved, (apply(after, c) - apply(before, c)).norm());
    }
    if (moved < params_.convergence_px) {
      break;
    }
  }
  result.cur_H_ref = cur_H_norm * norm_T_ref;
  result.gain = gain;
  result.bias = bias;
  if (!finite || !result.cur_H_ref.allFinite()) {
    return result;
  }
  // ZNCC of the final warp against the template over the samples inside the image.
  warp();
  std::vector<double> ws, ts;
  for (const cv::Point& p : samples_) {
    const double w = warped.at<float>(p);
    if (std::isfinite(w)) {
      ws.push_back(w);
      ts.push_back(template_.at<float>(p));
    }
  }
  result.visible_fraction = static_cast<double>(ws.size()) / static_cast<double>(samples_.size());
  if (ws.size() < 2) {
    return result;
  }
  const Eigen::Map<const Eigen::VectorXd> wv(ws.data(), static_cast<Eigen::Index>(ws.size()));
  const Eigen::Map<const Eigen::VectorXd> tv(ts.data(), static_cast<Eigen::Index>(ts.size()));
  const Eigen::VectorXd wc = (wv.array() - wv.mean()).matrix();
  const Eigen::VectorXd tc = (tv.array() - tv.mean()).matrix();
  result.zncc = wc.dot(tc) / std::max(1e-12, wc.norm() * tc.norm());
  result.status = result.zncc >= params_.min_zncc && result.visible_fraction >= 0.25 ? vision::TrackStatus::tracked
                                                                                     : vision::TrackStatus::lost;
  return result;
}

}  // namespace vsnav::testutil
