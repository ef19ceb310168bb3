#pragma once

// A route of key views (teach and repeat): the views of the robot's camera at poses along a path, each of a planar
// landmark (a poster, a picture, any textured planar patch), in the order they are driven. Repeating the route
// drives to each key view's pose in turn by visual servoing on its landmark; the relative poses taught between
// them say where to look for the next landmark when it is out of view.

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <vector>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/navigation/mission_target.hpp"
#include "vsnav/vision/poster_quad.hpp"

namespace vsnav::navigation {

struct KeyView {
  std::string landmark;              //!< the landmark's name, for messages and maps (may be empty)
  cv::Mat reference_image;           //!< 8-bit grey view of the camera at the key view's pose
  vision::Quad reference_corners{};  //!< [px] the landmark's corners in it (top-left, top-right, bottom-right, bottom-left)
  std::optional<Eigen::Vector2d> landmark_size;  //!< [m] width and height of the landmark, when known
  /// The robot at this key view in the frame of the robot at the previous one (for the first: where teaching
  /// began), as the odometry measured it while teaching.
  geometry::Pose2 previous_T_key;
};

struct Route {
  std::vector<KeyView> key_views;  //!< in the order they are driven; the last is the goal
};

/// Throws InputError naming the key view and its field (`key_views[2].corners`): no key view, an empty or
/// non-grey image, images of different sizes, a corner that is not finite or outside its image, corners that do
/// not go round a quadrilateral of non-zero area, a landmark size that is not two positive lengths, a pose that is
/// not finite.
void validate(const Route& route);

/// The target of the leg to `key`: the robot's camera and mounts of `robot`, the key view's image, corners and
/// landmark size.
MissionTarget leg_target(const MissionTarget& robot, const KeyView& key);

/// The robot at each key view in the frame of where teaching began: the taught relative poses composed.
std::vector<geometry::Pose2> key_view_poses(const Route& route);

}  // namespace vsnav::navigation
