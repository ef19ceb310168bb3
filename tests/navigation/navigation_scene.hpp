#pragma once

// A small scene shared by the navigation tests, built in code: the thesis experiment's poster (0.558 × 0.735 m,
// centre 1.2 m high on the wall x = 7 facing −x), the robot's camera 0.1 m ahead of its axis, 0.9 m high, level,
// 640 × 480 with a 60° field of view, and the goal 1.8 m in front of the wall.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "vsnav/geometry/pinhole_camera.hpp"
#include "vsnav/geometry/pose2.hpp"
#include "vsnav/geometry/se3.hpp"
#include "vsnav/navigation/mission_target.hpp"
#include "vsnav/vision/homography_fit.hpp"
#include "vsnav/vision/landmark_tracker.hpp"
#include "vsnav/vision/synthetic_views.hpp"

namespace vsnav::navigation::testscene {

inline const geometry::Pose2 kGoal{5.2, 0.3, 0.0};
inline const Eigen::Isometry3d kRobotTCam = geometry::robot_T_cam(0.1, 0.0, 0.9);

inline geometry::PinholeCamera camera() {
  return geometry::PinholeCamera::from_horizontal_fov(640, 480, 1.0471975511965976);
}

/// The poster's corners in the world (top-left, top-right, bottom-right, bottom-left as the robot sees them).
inline std::array<Eigen::Vector3d, 4> poster_corners() {
  const double w = 0.279;
  const double h = 0.3675;
  return {Eigen::Vector3d(7.0, 0.3 + w, 1.2 + h), Eigen::Vector3d(7.0, 0.3 - w, 1.2 + h),
          Eigen::Vector3d(7.0, 0.3 - w, 1.2 - h), Eigen::Vector3d(7.0, 0.3 + w, 1.2 - h)};
}

inline Eigen::Isometry3d world_T_cam(const geometry::Pose2& world_T_robot) {
  return geometry::to_isometry3(world_T_robot) * kRobotTCam;
}

/// The camera in the odometry frame for an odometry pose (the same mount; the odometry frame starts at the start).
inline Eigen::Isometry3d odom_T_cam(const geometry::Pose2& odom_T_robot) { return world_T_cam(odom_T_robot); }

/// The poster's corners in the camera frame of a robot at `world_T_robot` [m].
inline std::array<Eigen::Vector3d, 4> cam_corners(const geometry::Pose2& world_T_robot) {
  const Eigen::Isometry3d cam_T_world = world_T_cam(world_T_robot).inverse();
  std::array<Eigen::Vector3d, 4> corners;
  for (std::size_t i = 0; i < 4; ++i) {
    corners[i] = cam_T_world * poster_corners()[i];
  }
  return corners;
}

/// The corners' pixels from `world_T_robot` (possibly outside the image; nothing when one is behind it).
inline std::optional<vision::Quad> pixels(const geometry::Pose2& world_T_robot) {
  vision::Quad quad;
  const auto corners = cam_corners(world_T_robot);
  for (std::size_t i = 0; i < 4; ++i) {
    const auto pixel = camera().project(corners[i]);
    if (!pixel) {
      return std::nullopt;
    }
    quad[i] = *pixel;
  }
  return quad;
}

/// The target: a grey reference image of the camera's size (its content matters only to the tracker) with
/// the true corners at the goal.
inline MissionTarget target(bool known_size = false) {
  MissionTarget t;
  t.camera = camera();
  t.reference_image = cv::Mat(480, 640, CV_8UC1, cv::Scalar(128));
  t.reference_corners = *pixels(kGoal);
  t.robot_T_cam = kRobotTCam;
  t.robot_T_laser = {0.15, 0.0, 0.0};
  if (known_size) {
    t.poster_size = Eigen::Vector2d(0.558, 0.735);
  }
  return t;
}

/// What an exact tracker reports from `world_T_robot`: the pixel homography reference → current and the corners.
inline vision::LandmarkObservation exact_observation(const geometry::Pose2& world_T_robot) {
  vision::LandmarkObservation observation;
  const vision::Quad reference = *pixels(kGoal);
  const vision::Quad current = *pixels(world_T_robot);
  std::vector<vision::PointMatch> matches;
  for (std::size_t i = 0; i < 4; ++i) {
    matches.push_back({reference[i], current[i]});
  }
  observation.status = vision::LandmarkStatus::tracked;
  observation.cur_H_ref = *vision::fit_full_homography(matches);
  observation.corners = current;
  return observation;
}

/// What a tracker reports for an image without the poster.
inline vision::LandmarkObservation lost_observation() {
  vision::LandmarkObservation observation;
  observation.status = vision::LandmarkStatus::lost;
  observation.corners.fill(Eigen::Vector2d::Zero());
  return observation;
}

/// A textured reference for the tracker: a procedural poster pasted into a grey 640 × 480 image where the
/// scene puts it at the goal (axis-aligned: the goal camera faces the poster).
inline MissionTarget textured_target() {
  MissionTarget t = target();
  const vision::Quad& c = t.reference_corners;
  const cv::Rect box(cv::Point(static_cast<int>(std::lround(c[0].x())), static_cast<int>(std::lround(c[0].y()))),
                     cv::Point(static_cast<int>(std::lround(c[2].x())), static_cast<int>(std::lround(c[2].y()))));
  vision::procedural_poster(box.width, box.height, 7).copyTo(t.reference_image(box));
  return t;
}

}  // namespace vsnav::navigation::testscene
