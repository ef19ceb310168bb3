#include "vsnav_ros/static_transforms.hpp"

namespace vsnav::ros_adapter {

void StaticTransforms::set(const std::string& parent, const std::string& child, const Eigen::Isometry3d& parent_T_child) {
  parent_of_[child] = {parent, parent_T_child};
}

std::map<std::string, Eigen::Isometry3d> StaticTransforms::ancestors(const std::string& frame) const {
  std::map<std::string, Eigen::Isometry3d> result{{frame, Eigen::Isometry3d::Identity()}};
  std::string current = frame;
  Eigen::Isometry3d current_T_frame = Eigen::Isometry3d::Identity();
  // At most one step per known transform: a longer walk is a loop of parents.
  for (std::size_t step = 0; step < parent_of_.size(); ++step) {
    const auto found = parent_of_.find(current);
    if (found == parent_of_.end()) {
      break;  // the root
    }
    current_T_frame = found->second.second * current_T_frame;
    current = found->second.first;
    if (!result.emplace(current, current_T_frame).second) {
      break;  // a loop: the frame is its own ancestor
    }
  }
  return result;
}

std::optional<Eigen::Isometry3d> StaticTransforms::lookup(const std::string& target, const std::string& source) const {
  const std::map<std::string, Eigen::Isometry3d> above_target = ancestors(target);
  std::string current = source;
  Eigen::Isometry3d current_T_source = Eigen::Isometry3d::Identity();
  for (std::size_t step = 0; step <= parent_of_.size(); ++step) {
    const auto common = above_target.find(current);
    if (common != above_target.end()) {
      return common->second.inverse() * current_T_source;  // target_T_ancestor · ancestor_T_source
    }
    const auto found = parent_of_.find(current);
    if (found == parent_of_.end()) {
      return std::nullopt;  // source's root is not above target
    }
    current_T_source = found->second.second * current_T_source;
    current = found->second.first;
  }
  return std::nullopt;
}

std::string StaticTransforms::chain(const std::string& frame) const {
  std::string text = "'" + frame + "'";
  std::string current = frame;
  for (std::size_t step = 0; step < parent_of_.size(); ++step) {
    const auto found = parent_of_.find(current);
    if (found == parent_of_.end()) {
      break;
    }
    current = found->second.first;
    text += " ← '" + current + "'";
  }
  return text;
}

}  // namespace vsnav::ros_adapter
