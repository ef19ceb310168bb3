#include "vsnav/navigation/route.hpp"

#include <cmath>
#include <string>

#include "vsnav/error.hpp"

namespace vsnav::navigation {

namespace {

std::string field(std::size_t index, const std::string& name) {
  return "key_views[" + std::to_string(index) + "]." + name;
}

void validate_key_view(const KeyView& key, std::size_t index, const cv::Size& image_size) {
  const cv::Mat& image = key.reference_image;
  if (image.empty() || image.type() != CV_8UC1) {
    throw InputError(field(index, "image") + ": must be a non-empty 8-bit grey image");
  }
  if (image.size() != image_size) {
    throw InputError(field(index, "image") + ": is " + std::to_string(image.cols) + " × " + std::to_string(image.rows) +
                     " px, but key_views[0].image is " + std::to_string(image_size.width) + " × " +
                     std::to_string(image_size.height) + " px (one camera takes every key view)");
  }
  for (std::size_t i = 0; i < key.reference_corners.size(); ++i) {
    const Eigen::Vector2d& corner = key.reference_corners[i];
    if (!(corner.allFinite() && corner.x() >= 0.0 && corner.y() >= 0.0 && corner.x() <= image.cols - 1.0 &&
          corner.y() <= image.rows - 1.0)) {
      throw InputError(field(index, "corners") + ": corner " + std::to_string(i) + " is not inside the image");
    }
  }
  // Top-left, top-right, bottom-right, bottom-left go clockwise on screen: a positive signed area.
  if (!(vision::signed_area(key.reference_corners) > 1.0)) {
    throw InputError(field(index, "corners") +
                     ": must go round the landmark top-left, top-right, bottom-right, bottom-left (clockwise on the "
                     "image), enclosing more than 1 px²");
  }
  if (key.landmark_size && !(key.landmark_size->allFinite() && (key.landmark_size->array() > 0.0).all())) {
    throw InputError(field(index, "landmark_size") + ": must be two positive lengths [m]");
  }
  const geometry::Pose2& pose = key.previous_T_key;
  if (!(std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(pose.theta))) {
    throw InputError(field(index, "from_previous") + ": must be finite");
  }
}

}  // namespace

void validate(const Route& route) {
  if (route.key_views.empty()) {
    throw InputError("key_views: a route needs at least one key view");
  }
  const cv::Size image_size = route.key_views.front().reference_image.size();
  for (std::size_t i = 0; i < route.key_views.size(); ++i) {
    validate_key_view(route.key_views[i], i, image_size);
  }
}

MissionTarget leg_target(const MissionTarget& robot, const KeyView& key) {
  MissionTarget target = robot;
  target.reference_image = key.reference_image;
  target.reference_corners = key.reference_corners;
  target.poster_size = key.landmark_size;
  return target;
}

std::vector<geometry::Pose2> key_view_poses(const Route& route) {
  std::vector<geometry::Pose2> poses;
  poses.reserve(route.key_views.size());
  geometry::Pose2 start_T_key;
  for (const KeyView& key : route.key_views) {
    start_T_key = start_T_key * key.previous_T_key;
    poses.push_back(start_T_key);
  }
  return poses;
}

}  // namespace vsnav::navigation
