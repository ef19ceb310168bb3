#pragma once

// camera.mp4 (`vsnav run --video`): what the robot's camera saw, with the target it tracked drawn in green,
// the virtual target it estimated while the target was out of sight in orange (clipped where it leaves the
// image; an orange arrow points towards it when it is wholly outside), and the time, behaviour and target
// state written in a band at the bottom of every frame; the obstacles the laser tracks (issue #23) boxed where the
// camera sees them, magenta moving and grey static, with their ids. Frames are written as the run goes.

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <opencv2/videoio.hpp>
#include <optional>
#include <string>
#include <vector>

#include "vsnav/report/mission_record.hpp"

namespace vsnav::report {

/// A tracked obstacle where the image shows it: the box of a standing body of its radius.
struct TrackBox {
  int id = 0;                                        //!< the track's
  bool moving = false;                               //!< classified moving
  Eigen::Vector2d top_left = Eigen::Vector2d::Zero();  //!< [px]
  Eigen::Vector2d bottom_right = Eigen::Vector2d::Zero();  //!< [px]
};

/// One camera image of a mission and what the navigator made of it.
struct CameraFrame {
  double t = 0.0;                                              //!< [s] when it was taken
  cv::Mat image;                                               //!< 8-bit grey (CV_8UC1) or colour (CV_8UC3)
  std::optional<std::array<Eigen::Vector2d, 4>> tracked_corners;  //!< [px] the tracked target's corners
  std::optional<std::array<Eigen::Vector2d, 4>> virtual_corners;  //!< [px] the estimated target's corners
  std::string behavior;                                        //!< the active behaviour
  TargetState target = TargetState::unseen;
  std::vector<TrackBox> tracks;                                //!< the tracked obstacles in view
};

/// The frame as the video shows it: a colour copy of the image with the corners and the caption drawn.
/// Throws InputError for an empty image or one of another type.
cv::Mat annotate_camera_frame(const CameraFrame& frame);

class MissionVideoWriter {
 public:
  /// Opens `path` for frames of `frame_size` [px] at `fps` [1/s] (> 0). Tries H.264 (`avc1`, which browsers
  /// play in report.html) and then MPEG-4 part 2 (`mp4v`); throws InputError saying so when OpenCV can write
  /// neither (its FFmpeg backend is missing), or for a bad size or rate.
  MissionVideoWriter(const std::filesystem::path& path, cv::Size frame_size, double fps);

  /// Annotates and appends `frame`; throws InputError when its image is not of the size given at opening.
  void write(const CameraFrame& frame);

  /// The FourCC in use: "avc1" or "mp4v".
  const std::string& codec() const { return codec_; }
  int frames_written() const { return frames_; }

 private:
  cv::VideoWriter writer_;
  cv::Size size_;
  std::string codec_;
  int frames_ = 0;
};

}  // namespace vsnav::report
