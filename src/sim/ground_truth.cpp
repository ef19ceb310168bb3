#include "vsnav/sim/ground_truth.hpp"

#include <cmath>

namespace vsnav::sim {

std::array<std::optional<Eigen::Vector2d>, 4> poster_corners_in_image(const Poster& poster, const LevelCameraPose& pose,
                                                                      const geometry::PinholeCamera& camera) {
  const Eigen::Isometry3d optical_T_world = pose.world_T_optical().inverse();
  const auto corners = poster.corners();
  std::array<std::optional<Eigen::Vector2d>, 4> pixels;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    pixels[k] = camera.project(optical_T_world * corners[k]);
  }
  return pixels;
}

bool poster_fully_visible(const World& world, const Poster& poster, const LevelCameraPose& pose,
                          const geometry::PinholeCamera& camera, double margin_px) {
  const Eigen::Isometry3d optical_T_world = pose.world_T_optical().inverse();
  for (const Eigen::Vector3d& corner : poster.corners()) {
    if (!camera.is_visible(optical_T_world * corner, margin_px)) {
      return false;
    }
  }
  // Lines of sight to points a hair in front of the poster, so that its own wall does not block them.
  const Eigen::Vector3d eye = pose.world_T_optical().translation();
  const Eigen::Vector3d lift(poster.normal().x() * 1e-3, poster.normal().y() * 1e-3, 0.0);
  const auto corners = poster.corners();
  const Eigen::Vector3d center = 0.25 * (corners[0] + corners[1] + corners[2] + corners[3]);
  for (const Eigen::Vector3d& point : {corners[0], corners[1], corners[2], corners[3], center}) {
    // Pulled 1 % towards the centre: a corner exactly on an adjacent wall must not count as hidden.
    if (line_of_sight_blocked(world, eye, point + 0.01 * (center - point) + lift)) {
      return false;
    }
  }
  return true;
}

bool poster_out_of_view(const Poster& poster, const LevelCameraPose& pose, const geometry::PinholeCamera& camera) {
  // The poster's vertical edges as rays on the floor plan; it is out of view when both lie outside the
  // horizontal field of view on the same side, or both behind the camera.
  const auto corners = poster.corners();
  const geometry::Pose2 camera_T_world = pose.world_T_camera.inverse();
  const auto& k = camera.intrinsics();
  const double half_left = std::atan2(k.uc + 0.5, k.fu);                    // angle of the image's left border
  const double half_right = std::atan2(camera.width() - 0.5 - k.uc, k.fu);  // and of its right border
  int left_of_view = 0;
  int right_of_view = 0;
  for (const int index : {0, 1}) {
    const Eigen::Vector2d p = camera_T_world * corners[index].head<2>();  // x forward, y left
    const double bearing = std::atan2(p.y(), p.x());                       // > 0 to the left
    left_of_view += bearing > half_left ? 1 : 0;
    right_of_view += bearing < -half_right ? 1 : 0;
  }
  // Two edges on opposite sides outside the view, going round behind the camera, also leave the view empty:
  // then the poster spans more than the field of view the back way.
  const Eigen::Vector2d a = camera_T_world * corners[0].head<2>();
  const Eigen::Vector2d b = camera_T_world * corners[1].head<2>();
  const bool spans_behind = a.x() < 0.0 && b.x() < 0.0;
  return left_of_view == 2 || right_of_view == 2 || (left_of_view + right_of_view == 2 && spans_behind);
}

double robot_clearance(const World& world, const Eigen::Vector2d& position, double radius) {
  return distance_to_nearest_surface(world, position) - radius;
}

}  // namespace vsnav::sim
