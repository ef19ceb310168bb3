#pragma once

// n*, the poster plane's normal in the goal camera's frame, voted for by the tracked views (THESIS §7 decomposes
// each view's homography and must choose between its two solutions). The true n* is the same in every view; the
// other solution's normal moves with the camera's translation. Averaging the solution each view's prior picks
// locks onto the wrong branch once early, far views have pulled the average towards it (random room 1013: 26° off,
// the goal put 20 cm beside itself at 0.3 m from it). So each view votes for both solutions' normals, as their yaw
// about the camera's vertical (a poster on a wall is level: n* has no vertical part), each vote a Gaussian of
// kVoteWidth; n* is the best-voted yaw, refined as the mean over the views of their solution nearest to it (exact
// for exact views). A wide prior towards the optical axis (the reference view faces the poster) breaks the tie of
// two consistent branches (a straight approach keeps the wrong one still too).

#include <Eigen/Core>
#include <deque>
#include <optional>
#include <span>
#include <vector>

#include "vsnav/geometry/homography.hpp"

namespace vsnav::navigation {

class PlaneNormalVote {
 public:
  /// `camera_up`: the vertical in the camera frame (−y for a level camera), non-zero.
  explicit PlaneNormalVote(const Eigen::Vector3d& camera_up);

  /// One view's decompositions, each voted for with `weight` > 0 (how well the view observes n); solutions whose
  /// normal is not level (a wall is vertical) or faces away from the camera are left out.
  void add(std::span<const geometry::HomographyDecomposition> solutions, double weight);

  /// The best-voted level normal (unit, facing the camera: z > 0); nothing before the first vote.
  std::optional<Eigen::Vector3d> normal() const { return normal_; }

 private:
  struct ViewVote {
    std::vector<double> yaws;  // [rad] of the view's level solutions
    double weight = 0.0;
  };

  double yaw_of(const Eigen::Vector3d& n) const;
  static double nearest_yaw(const ViewVote& view, double yaw);
  // The best-voted yaw, refined on the views.
  double voted_yaw() const;
  // The mode of the views' votes nearest to `yaw`.
  double mean_shift(double yaw) const;
  // The views' votes at `yaw` times the prior.
  double score_at(double yaw) const;

  Eigen::Vector3d forward_;  // the optical axis made level
  Eigen::Vector3d side_;     // level, ⊥ forward_
  Eigen::Vector3d up_;
  std::vector<double> votes_;  // per yaw bin over (−π/2, π/2), each vote spread as a Gaussian
  std::deque<ViewVote> views_;  // the latest views' votes, for the refinement
  std::optional<Eigen::Vector3d> normal_;
};

}  // namespace vsnav::navigation
