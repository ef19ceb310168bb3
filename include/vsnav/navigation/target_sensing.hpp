#pragma once

// The sense stage's target (THESIS §7 perception and estimation): the target memory decides whether the landmark
// tracker runs on the tick's image (while the target is tracked, never seen and expected nowhere, or estimated
// inside the image — lost, or a route's next landmark expected there, then at a lower rate; not while the estimate
// puts it out of view, which saves the detector's time), and turns what the tracker found, or did not, into the
// tracked or virtual target.

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>
#include <optional>

#include "vsnav/navigation/mission_target.hpp"
#include "vsnav/navigation/target_memory.hpp"
#include "vsnav/vision/landmark_tracker.hpp"

namespace vsnav::navigation {

struct TargetSighting {
  TargetEstimate estimate;
  bool detector_ran = false;  //!< the landmark detector ran on this tick's image
};

class TargetSensing {
 public:
  /// `tracker` holds the target's reference model (costly to build: Navigator::restart keeps it).
  TargetSensing(const MissionTarget& target, const TargetMemoryParams& memory, vision::LandmarkTracker&& tracker);

  /// Takes the tick's image at `stamp` [s], if any, with the camera's pose in the odometry frame at that tick.
  TargetSighting update(double stamp, const std::optional<cv::Mat>& image, const Eigen::Isometry3d& odom_T_cam);

  const TargetMemory& memory() const { return memory_; }
  /// The target not seen yet is expected with the goal camera there (TargetMemory::expect_at). Until it is seen it
  /// is looked for at most every `look_period` [s] (≥ 0) where the estimate puts it in view: a route's next
  /// landmark is often in view but too far or behind a door frame to be found, for many seconds.
  void expect_at(const Eigen::Isometry3d& odom_T_goal_cam, double look_period);
  /// The tracker, reset: its reference model for the next mission.
  vision::LandmarkTracker take_tracker() &&;

 private:
  bool worth_looking(double stamp) const;

  vision::LandmarkTracker tracker_;
  TargetMemory memory_;
  geometry::PinholeCamera camera_;
  bool loss_handling_;
  double expected_look_period_ = 0.0;  // [s] expect_at's
  std::optional<double> last_look_;    // [s] when the detector last ran on an image

};

}  // namespace vsnav::navigation
