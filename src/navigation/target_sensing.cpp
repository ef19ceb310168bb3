#include "vsnav/navigation/target_sensing.hpp"

#include <utility>

namespace vsnav::navigation {

namespace {

// The observation of an image the tracker was not run on: the target is not in it, as far as anyone knows.
vision::LandmarkObservation not_looked_for() {
  vision::LandmarkObservation observation;
  observation.status = vision::LandmarkStatus::lost;
  observation.corners.fill(Eigen::Vector2d::Zero());
  return observation;
}

}  // namespace

TargetSensing::TargetSensing(const MissionTarget& target, const TargetMemoryParams& memory,
                             vision::LandmarkTracker&& tracker)
    : tracker_(std::move(tracker)),
      memory_(target, memory),
      camera_(target.camera),
      loss_handling_(memory.loss_handling) {}

void TargetSensing::expect_at(const Eigen::Isometry3d& odom_T_goal_cam, double look_period) {
  memory_.expect_at(odom_T_goal_cam);
  expected_look_period_ = look_period;
}

bool TargetSensing::worth_looking(double stamp) const {
  const TargetEstimate& previous = memory_.estimate();
  const bool expected = !memory_.has_seen() && previous.state == TargetState::estimated;
  if (!memory_.has_seen() && !expected) {
    return true;  // never seen and expected nowhere: it may be anywhere in the image
  }
  constexpr double kStampRounding = 1e-6;  // [s] 3 × (1/15 s) is a period of 0.2 s, as stamps are rounded
  if (expected && last_look_ && stamp - *last_look_ < expected_look_period_ - kStampRounding) {
    return false;
  }
  return previous.state == TargetState::visible || !loss_handling_ || camera_.is_visible(previous.cam_centre);
}

TargetSighting TargetSensing::update(double stamp, const std::optional<cv::Mat>& image,
                                     const Eigen::Isometry3d& odom_T_cam) {
  TargetSighting sighting;
  std::optional<vision::LandmarkObservation> observation;
  if (image) {
    if (worth_looking(stamp)) {
      observation = tracker_.update(*image);
      sighting.detector_ran = observation->detector_ran;
      if (sighting.detector_ran) {
        last_look_ = stamp;
      }
    } else {
      observation = not_looked_for();
      tracker_.reset();
    }
  }
  sighting.estimate = memory_.update(observation, odom_T_cam);
  return sighting;
}

vision::LandmarkTracker TargetSensing::take_tracker() && {
  tracker_.reset();
  return std::move(tracker_);
}

}  // namespace vsnav::navigation
