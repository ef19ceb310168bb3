#pragma once

// What defines the goal of a mission (THESIS §1): the reference image of the poster taken at the goal pose,
// the poster's corners in it, and how the robot's camera and laser are mounted.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>
#include <optional>

#include "vsnav/geometry/pinhole_camera.hpp"
#include "vsnav/geometry/pose2.hpp"
#include "vsnav/vision/poster_quad.hpp"

namespace vsnav::navigation {

struct MissionTarget {
  cv::Mat reference_image;           //!< 8-bit grey view of the camera at the goal pose
  vision::Quad reference_corners{};  //!< [px] the poster's corners in it (top-left, top-right, bottom-right, bottom-left)
  geometry::PinholeCamera camera = geometry::PinholeCamera::from_horizontal_fov(640, 480, 1.0471975511965976);
  Eigen::Isometry3d robot_T_cam = Eigen::Isometry3d::Identity();  //!< the camera's optical frame on the robot
  geometry::Pose2 robot_T_laser;     //!< the laser's mounting pose on the robot's floor plane
  /// [m] width and height of the poster when they are known: enables the known-target estimation (PnP on
  /// the poster's model, `memory.model: known-target`). Absent: only the unknown-planar-target method works.
  std::optional<Eigen::Vector2d> poster_size;
  /// [m] present when the camera is the left one of a rectified stereo pair whose right camera sits this far
  /// to its right (along the optical x axis): enables stereo visual odometry (`motion: stereo`).
  std::optional<double> stereo_baseline;
};

/// Throws InputError naming the field: an empty or non-grey reference image, corners that are not finite or
/// not inside it, a reference image whose size differs from the camera's, a non-positive poster size or
/// stereo baseline.
void validate(const MissionTarget& target);

}  // namespace vsnav::navigation
