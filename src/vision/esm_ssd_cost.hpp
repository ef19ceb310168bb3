#pragma once

// Private to the vision module: the cost ESM minimizes (THESIS §3), apart from its warp (sl3_warp.hpp), as ViSP
// splits vpTemplateTrackerSSDESM from the warp: the SSD between the warped image and the template under an affine
// illumination change a T + b, optionally reweighted by Tukey's biweight, and its Gauss–Newton normal equations.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

namespace vsnav::vision::detail {

using EsmJacobian = Eigen::Matrix<float, Eigen::Dynamic, 10, Eigen::ColMajor>;

/// Rows of the Jacobian summed in float before the sum moves to double.
inline constexpr Eigen::Index kNormalEquationBlockRows = 1024;

/// Columns 8 and 9 of the Jacobian, the residual's derivatives by the gain a and the bias b (0 at masked samples,
/// or everywhere when the illumination is not estimated).
template <typename Jacobian, typename Mask, typename Values>
void write_gain_bias_columns(Jacobian&& J, const Mask& mask, const Values& template_values, bool estimate_gain_bias) {
  if (estimate_gain_bias) {
    J.col(8).array() = -mask * template_values;
    J.col(9).array() = -mask;
  } else {
    J.template rightCols<2>().setZero();
  }
}

/// Tukey IRLS: scales the rows of J and r by the square root of each sample's weight, the scale σ = 1.4826 ·
/// median |r| over the valid samples (mask > 0; masked samples have zero rows, which any weight keeps zero), with
/// a floor of one grey level so that a perfect fit does not turn sensor noise into outliers. `cutoff_sigmas`: c in
/// units of σ. `abs_residuals` is scratch.
inline void tukey_reweight(Eigen::Ref<EsmJacobian> J, Eigen::Ref<Eigen::VectorXf> r, const Eigen::ArrayXf& mask,
                           double cutoff_sigmas, std::vector<float>& abs_residuals) {
  abs_residuals.clear();
  for (Eigen::Index s = 0; s < r.size(); ++s) {
    if (mask(s) > 0.0f) {
      abs_residuals.push_back(std::abs(r(s)));
    }
  }
  if (abs_residuals.empty()) {
    return;
  }
  const auto middle = abs_residuals.begin() + static_cast<std::ptrdiff_t>(abs_residuals.size() / 2);
  std::nth_element(abs_residuals.begin(), middle, abs_residuals.end());
  const float cutoff = static_cast<float>(cutoff_sigmas) * std::max(1.4826f * *middle, 1.0f);
  const float inv_cutoff_sq = 1.0f / (cutoff * cutoff);
  // Tukey's biweight w = (1 − (r/c)²)² for |r| < c, else 0; IRLS scales each row by √w = 1 − (r/c)².
  for (Eigen::Index s = 0; s < r.size(); ++s) {
    const float t = r(s) * r(s) * inv_cutoff_sq;
    const float root_weight = t < 1.0f ? 1.0f - t : 0.0f;
    J.row(s) *= root_weight;
    r(s) *= root_weight;
  }
}

struct NormalEquations {
  Eigen::Matrix<double, 10, 10> JtJ = Eigen::Matrix<double, 10, 10>::Zero();
  Eigen::Matrix<double, 10, 1> Jtr = Eigen::Matrix<double, 10, 1>::Zero();
};

/// JᵀJ and Jᵀr: a float product per block of rows (vectorized by Eigen) summed in double, so that tens of
/// thousands of samples lose no precision the convergence test (thousandths of a pixel) notices.
template <typename Jacobian, typename Residual>
NormalEquations normal_equations(const Jacobian& J, const Residual& r) {
  NormalEquations equations;
  const Eigen::Index n = J.rows();
  for (Eigen::Index first = 0; first < n; first += kNormalEquationBlockRows) {
    const Eigen::Index rows = std::min(kNormalEquationBlockRows, n - first);
    const auto block = J.middleRows(first, rows);
    Eigen::Matrix<float, 10, 10> block_JtJ = Eigen::Matrix<float, 10, 10>::Zero();
    block_JtJ.template selfadjointView<Eigen::Lower>().rankUpdate(block.transpose());
    equations.JtJ += block_JtJ.template cast<double>();
    equations.Jtr += (block.transpose() * r.segment(first, rows)).template cast<double>();
  }
  equations.JtJ = equations.JtJ.template selfadjointView<Eigen::Lower>();
  return equations;
}

}  // namespace vsnav::vision::detail
