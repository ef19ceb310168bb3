#include "vsnav/navigation/plane_normal_vote.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "vsnav/error.hpp"

namespace vsnav::navigation {

namespace {

constexpr double kBinWidth = 0.25 * M_PI / 180.0;  // [rad]
constexpr int kBins = 720;                          // (−π/2, π/2)
constexpr double kVoteWidth = 1.0 * M_PI / 180.0;   // [rad] σ of one vote: a near view's normal is this good
constexpr double kPriorWidth = 45.0 * M_PI / 180.0; // [rad] σ of the prior towards the optical axis
constexpr double kMaxTilt = 0.25;                   // [1] |n·up| of a solution still taken as level
constexpr std::size_t kRefinedViews = 500;          // the latest views the peak is refined on (33 s at 15 Hz)

double bin_yaw(int bin) { return -0.5 * M_PI + (bin + 0.5) * kBinWidth; }

}  // namespace

double PlaneNormalVote::nearest_yaw(const ViewVote& view, double yaw) {
  return *std::min_element(view.yaws.begin(), view.yaws.end(),
                           [yaw](double a, double b) { return std::abs(a - yaw) < std::abs(b - yaw); });
}

PlaneNormalVote::PlaneNormalVote(const Eigen::Vector3d& camera_up) : votes_(kBins, 0.0) {
  if (!camera_up.allFinite() || camera_up.norm() == 0.0) {
    throw InputError("PlaneNormalVote: the camera's vertical must be finite and non-zero");
  }
  up_ = camera_up.normalized();
  const Eigen::Vector3d level_axis = Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ().dot(up_) * up_;
  if (level_axis.norm() < 1e-6) {
    throw InputError("PlaneNormalVote: the camera looks straight up or down");
  }
  forward_ = level_axis.normalized();
  side_ = up_.cross(forward_);
}

double PlaneNormalVote::yaw_of(const Eigen::Vector3d& n) const { return std::atan2(n.dot(side_), n.dot(forward_)); }

void PlaneNormalVote::add(std::span<const geometry::HomographyDecomposition> solutions, double weight) {
  const int reach = static_cast<int>(std::ceil(3.0 * kVoteWidth / kBinWidth));
  ViewVote view{{}, weight};
  for (const geometry::HomographyDecomposition& solution : solutions) {
    const Eigen::Vector3d n = solution.n.normalized();
    const double yaw = yaw_of(n);
    if (std::abs(n.dot(up_)) > kMaxTilt || std::abs(yaw) >= 0.5 * M_PI) {
      continue;
    }
    const int centre = static_cast<int>(std::floor((yaw + 0.5 * M_PI) / kBinWidth));
    for (int bin = std::max(0, centre - reach); bin <= std::min(kBins - 1, centre + reach); ++bin) {
      const double offset = (bin_yaw(bin) - yaw) / kVoteWidth;
      votes_[bin] += weight * std::exp(-0.5 * offset * offset);
    }
    view.yaws.push_back(yaw);
  }
  if (view.yaws.empty()) {
    return;
  }
  views_.push_back(std::move(view));
  if (views_.size() > kRefinedViews) {
    views_.pop_front();
  }
  const double yaw = voted_yaw();
  normal_ = std::sin(yaw) * side_ + std::cos(yaw) * forward_;
}

double PlaneNormalVote::mean_shift(double yaw) const {
  // On each view's solution nearest to the estimate, with a kernel narrowing from a vote's width to a twentieth
  // of it: exact views give the exact normal, noisy ones the mean of their noise.
  for (double width = kVoteWidth; width > 0.04 * kVoteWidth; width *= 0.5) {
    for (int pass = 0; pass < 3; ++pass) {
      double weight = 0.0;
      double weighted_yaw = 0.0;
      for (const ViewVote& view : views_) {
        const double nearest = nearest_yaw(view, yaw);
        const double offset = (nearest - yaw) / width;
        const double kernel = view.weight * std::exp(-0.5 * offset * offset);
        weight += kernel;
        weighted_yaw += kernel * nearest;
      }
      if (weight > 1e-300) {
        yaw = weighted_yaw / weight;
      }
    }
  }
  return yaw;
}

double PlaneNormalVote::score_at(double yaw) const {
  double votes = 0.0;
  for (const ViewVote& view : views_) {
    const double offset = (nearest_yaw(view, yaw) - yaw) / kVoteWidth;
    votes += view.weight * std::exp(-0.5 * offset * offset);
  }
  const double prior = yaw / kPriorWidth;
  return votes * std::exp(-0.5 * prior * prior);
}

double PlaneNormalVote::voted_yaw() const {
  const auto score = [this](int bin) {
    const double yaw = bin_yaw(bin) / kPriorWidth;
    return votes_[bin] * std::exp(-0.5 * yaw * yaw);
  };
  // The two best peaks of the histogram (the second beyond a vote's reach of the first), each refined and scored
  // where its mode lies: binning alone can tip a near tie the wrong way.
  const int reach = static_cast<int>(std::ceil(3.0 * kVoteWidth / kBinWidth));
  int first = 0;
  for (int bin = 1; bin < kBins; ++bin) {
    if (score(bin) > score(first)) {
      first = bin;
    }
  }
  std::optional<int> second;
  for (int bin = 0; bin < kBins; ++bin) {
    if (std::abs(bin - first) > reach && score(bin) > 0.0 && (!second || score(bin) > score(*second))) {
      second = bin;
    }
  }
  // The modes started from the two peaks and from the newest view's solutions (a near tie within one peak).
  std::vector<double> starts{bin_yaw(first)};
  if (second) {
    starts.push_back(bin_yaw(*second));
  }
  starts.insert(starts.end(), views_.back().yaws.begin(), views_.back().yaws.end());
  double best_yaw = 0.0;
  double best_score = -1.0;
  for (const double start : starts) {
    const double yaw = mean_shift(start);
    const double at = score_at(yaw);
    if (at > best_score) {
      best_score = at;
      best_yaw = yaw;
    }
  }
  return best_yaw;
}

}  // namespace vsnav::navigation
