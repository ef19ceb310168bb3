#pragma once

// The visual-servoing simulations of THESIS §6: the unicycle with a forward camera servoes towards the
// pose where the reference image of a 4-point planar target (the poster's corners) was taken, with the
// laws of vsnav::control chosen by name, from exact features or features with pixel noise.
//
// Perception is the camera's: the corners are projected and (optionally) perturbed in pixels; the laws get
// normalized points, and the pose they need comes from the homography between the reference and current
// corners (normalized DLT), decomposed (geometry::decompose_homography + select_decomposition) and scaled by
// the poster's distance in the reference view, which the reference image is taken to know (THESIS §7
// estimates it from odometry). Depths of the points follow from that pose.

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vsnav/control/servo_law.hpp"
#include "vsnav/control/unicycle.hpp"
#include "vsnav/geometry/pinhole_camera.hpp"
#include "vsnav/geometry/pose2.hpp"
#include "vsnav/geometry/se3.hpp"

namespace vsnav::experiments {

/// The world is the goal frame: the robot at the desired pose sits at the origin heading +x; the poster
/// hangs vertically in front of it, centred on the camera's optical axis, `goal_distance` from the camera.
struct ServoScenario {
  geometry::PinholeCamera camera = geometry::PinholeCamera::from_horizontal_fov(640, 480, 1.0471975511965976);
  Eigen::Isometry3d robot_T_cam = geometry::robot_T_cam(0.2, 0.0, 1.0);  //!< 0.2 m ahead, 1 m high, level
  double goal_distance = 1.0;   //!< [m] camera to poster at the desired pose (the poster fills 2/3 of the image)
  double poster_width = 0.558;  //!< [m] THESIS §1
  double poster_height = 0.735; //!< [m]
  double pixel_noise = 0.0;     //!< [px] standard deviation of the Gaussian noise on each corner, each frame
  std::uint64_t seed = 1;       //!< of the noise
  double sample_time = 0.1;     //!< [s]
  double max_duration = 200.0;  //!< [s] a run that has not stopped by then is cut ("time out")
  int growth_ticks = 5;         //!< ErrorGrowthStop for the laws without a stop of their own
  control::ServoLawParams law_params;
  control::VelocityLimits limits;
};

/// A start pose, named.
struct ServoStart {
  std::string label;             //!< e.g. "d3.0_y+1.5_h-30"
  geometry::Pose2 goal_T_robot;  //!< the robot's pose in the goal frame
};

/// The fixed start set of the servo-laws experiment: 1.5, 3 and 5 m behind the goal, lateral offsets −1.5,
/// 0 and +1.5 m, headings −30°, 0° and +30° (27 starts).
std::vector<ServoStart> servo_law_starts();

struct ServoSample {
  double t = 0.0;                    //!< [s]
  geometry::Pose2 pose;              //!< goal_T_robot
  geometry::UnicycleVelocity command;  //!< applied (after the velocity limits)
  double image_error = 0.0;          //!< ‖s − s*‖ over the corners, normalized units
};

struct ServoRun {
  std::vector<ServoSample> samples;
  double final_position_error_m = 0.0;
  double final_heading_error_deg = 0.0;
  double duration_s = 0.0;
  std::string stop_reason;             //!< "goal reached", "error grew", "time out", "target behind the camera"
  bool target_visible_throughout = true;  //!< every corner inside the 640 × 480 image at every tick
};

/// The pose of the current camera in the reference camera frame, from the corners (normalized) of the
/// reference and current views and the poster's distance in the reference view. Nothing when the
/// homography cannot be decomposed.
std::optional<Eigen::Isometry3d> desired_T_current_from_corners(const std::vector<Eigen::Vector2d>& desired,
                                                                const std::vector<Eigen::Vector2d>& current,
                                                                double reference_plane_distance);

/// Runs `law` (a control::servo_law_names() entry) from `start`. Throws ConfigError for an unknown law or
/// invalid parameters.
ServoRun simulate_servo(const std::string& law, const ServoStart& start, const ServoScenario& scenario);

}  // namespace vsnav::experiments
