#pragma once

#include <Eigen/Core>

namespace vsnav::vision {

/// One putative correspondence between the reference image and the current image, in whatever
/// coordinates the function receiving it states (pixels unless said otherwise).
struct PointMatch {
  Eigen::Vector2d ref = Eigen::Vector2d::Zero();  //!< point in the reference image
  Eigen::Vector2d cur = Eigen::Vector2d::Zero();  //!< the matching point in the current image
};

}  // namespace vsnav::vision
