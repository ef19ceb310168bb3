#pragma once

// The fixed transforms of a robot (what /tf_static carries): each frame with its parent and parent_T_child,
// looked up between any two frames of one tree, through chains of parents as tf2 does — a camera mounted on a
// bracket on base_link (base_link → camera_link → camera_optical), a laser on base_footprint beside base_link.
// C++17 and free of ROS types: the bag reader (bag_io.cpp) fills it, the replay looks the sensors' mounts up.

#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <string>
#include <utility>

namespace vsnav::ros_adapter {

class StaticTransforms {
 public:
  /// Adds the transform of `child` below `parent`, replacing an earlier one of `child` (tf_static keeps the
  /// latest per child frame).
  void set(const std::string& parent, const std::string& child, const Eigen::Isometry3d& parent_T_child);

  /// target_T_source: `source`'s frame in `target`'s, through their nearest common ancestor; the identity for
  /// the same frame. Nothing when the two are not in one tree (or the parents loop).
  std::optional<Eigen::Isometry3d> lookup(const std::string& target, const std::string& source) const;

  /// `frame` and its ancestors, "camera_optical ← camera_link ← base_link", for messages.
  std::string chain(const std::string& frame) const;

  bool empty() const { return parent_of_.empty(); }

 private:
  // Each frame's ancestors with ancestor_T_frame, the frame itself first (identity), up to its root.
  std::map<std::string, Eigen::Isometry3d> ancestors(const std::string& frame) const;

  std::map<std::string, std::pair<std::string, Eigen::Isometry3d>> parent_of_;  // child → (parent, parent_T_child)
};

}  // namespace vsnav::ros_adapter
