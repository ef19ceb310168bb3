#pragma once

// Ordered groups of points kept in one flat buffer (clusters of a scan, the chains of every obstacle), so
// that a pipeline can refill them scan after scan without allocating once their capacity has grown.

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

namespace vsnav::laser {

/// Half-open index range [begin, end) into a sequence.
struct IndexRange {
  std::size_t begin = 0;
  std::size_t end = 0;

  std::size_t size() const { return end - begin; }
  bool empty() const { return end == begin; }
};

/// A sequence of point groups; group i is a contiguous span of the shared buffer.
class PointGroups {
 public:
  /// Removes every group, keeping the capacity.
  void clear() {
    points_.clear();
    ends_.clear();
  }

  std::size_t size() const { return ends_.size(); }
  bool empty() const { return ends_.empty(); }

  /// Group `group` (< size()), in the order its points were added.
  std::span<const Eigen::Vector2d> operator[](std::size_t group) const {
    const std::size_t begin = group == 0 ? 0 : ends_[group - 1];
    return std::span<const Eigen::Vector2d>(points_).subspan(begin, ends_[group] - begin);
  }

  /// Every point of every group, group after group.
  std::span<const Eigen::Vector2d> all_points() const { return points_; }

  /// Adds a point to the group being built (the one the next close_group() ends).
  void add_point(const Eigen::Vector2d& point) { points_.push_back(point); }

  /// Ends the group being built: the points added since the previous close_group() form group size() − 1.
  void close_group() { ends_.push_back(points_.size()); }

  /// Makes the last group and the first one a single group, the last group's points first (a cluster that
  /// runs across the seam of a full-turn scan). In place, without allocating; nothing with fewer than 2 groups.
  void join_last_to_first() {
    if (ends_.size() < 2) {
      return;
    }
    const std::size_t last_begin = ends_[ends_.size() - 2];
    const std::size_t moved = points_.size() - last_begin;
    std::rotate(points_.begin(), points_.begin() + static_cast<std::ptrdiff_t>(last_begin), points_.end());
    ends_.pop_back();
    for (std::size_t& end : ends_) {
      end += moved;
    }
  }

  /// Adds a whole group.
  void add_group(std::span<const Eigen::Vector2d> group) {
    points_.insert(points_.end(), group.begin(), group.end());
    close_group();
  }

 private:
  std::vector<Eigen::Vector2d> points_;
  std::vector<std::size_t> ends_;  // one past the last point of each group
};

}  // namespace vsnav::laser
