#include "vsnav/report/mission_video.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "vsnav/error.hpp"

namespace vsnav::report {

namespace {

// BGR, as OpenCV draws: the tab10 green and orange of the plots.
const cv::Scalar kTrackedColor(44, 160, 44);
const cv::Scalar kVirtualColor(14, 127, 255);
const cv::Scalar kCaptionColor(255, 255, 255);
const cv::Scalar kMovingTrackColor(194, 119, 227);  // the tab10 pink of the map's tracks
const cv::Scalar kStaticTrackColor(160, 160, 160);

// A corner far outside the image (a virtual target beside the camera) is clamped before the conversion to
// int; cv::line clips what remains to the image.
constexpr double kPixelLimit = 1e5;  // [px]

cv::Point to_pixel(const Eigen::Vector2d& corner) {
  const auto clamp = [](double value) { return static_cast<int>(std::lround(std::clamp(value, -kPixelLimit, kPixelLimit))); };
  return {clamp(corner.x()), clamp(corner.y())};
}

void draw_quad(cv::Mat& image, const std::array<Eigen::Vector2d, 4>& corners, const cv::Scalar& color, int width) {
  for (std::size_t i = 0; i < corners.size(); ++i) {
    cv::line(image, to_pixel(corners[i]), to_pixel(corners[(i + 1) % corners.size()]), color, width, cv::LINE_AA);
  }
}

// A virtual target wholly outside the image is shown by an arrow from the image centre towards it, to the border.
void draw_pointer_if_outside(cv::Mat& image, const std::array<Eigen::Vector2d, 4>& corners) {
  const cv::Rect2d inside(0.0, 0.0, image.cols, image.rows);
  for (const Eigen::Vector2d& corner : corners) {
    if (inside.contains(cv::Point2d(corner.x(), corner.y()))) {
      return;
    }
  }
  const Eigen::Vector2d center(0.5 * image.cols, 0.5 * image.rows);
  Eigen::Vector2d toward = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& corner : corners) {
    toward += 0.25 * corner;
  }
  toward -= center;
  if (toward.norm() < 1e-9) {
    return;
  }
  // Scaled to stop 20 px inside the nearer border.
  const double scale = std::min((0.5 * image.cols - 20.0) / std::max(std::abs(toward.x()), 1e-9),
                                (0.5 * image.rows - 20.0) / std::max(std::abs(toward.y()), 1e-9));
  const Eigen::Vector2d tip = center + std::min(scale, 1.0) * toward;
  cv::arrowedLine(image, to_pixel(center), to_pixel(tip), kVirtualColor, 3, cv::LINE_AA, 0, 0.08);
}

}  // namespace

cv::Mat annotate_camera_frame(const CameraFrame& frame) {
  if (frame.image.empty() || (frame.image.type() != CV_8UC1 && frame.image.type() != CV_8UC3)) {
    throw InputError("annotate_camera_frame: the image must be 8-bit grey or colour and not empty");
  }
  cv::Mat out;
  if (frame.image.channels() == 1) {
    cv::cvtColor(frame.image, out, cv::COLOR_GRAY2BGR);
  } else {
    out = frame.image.clone();
  }
  if (frame.virtual_corners) {
    draw_quad(out, *frame.virtual_corners, kVirtualColor, 2);
    draw_pointer_if_outside(out, *frame.virtual_corners);
  }
  if (frame.tracked_corners) {
    draw_quad(out, *frame.tracked_corners, kTrackedColor, 2);
  }
  for (const TrackBox& track : frame.tracks) {
    const cv::Scalar colour = track.moving ? kMovingTrackColor : kStaticTrackColor;
    const cv::Point top_left(static_cast<int>(std::lround(track.top_left.x())),
                             static_cast<int>(std::lround(track.top_left.y())));
    cv::rectangle(out, top_left,
                  cv::Point(static_cast<int>(std::lround(track.bottom_right.x())),
                            static_cast<int>(std::lround(track.bottom_right.y()))),
                  colour, 1, cv::LINE_8);
    std::string label("#");  // appended: g++ 12 warns falsely (-Wrestrict) on "literal" + std::string
    label += std::to_string(track.id);
    cv::putText(out, label, top_left + cv::Point(2, 14), cv::FONT_HERSHEY_SIMPLEX, 0.45, colour, 1, cv::LINE_AA);
  }
  char caption[160];
  std::snprintf(caption, sizeof(caption), "t = %6.2f s   %s   target: %s", frame.t, frame.behavior.c_str(),
                std::string(target_state_name(frame.target)).c_str());
  // A dark band at the bottom (the floor, below any poster) keeps the caption readable on any image.
  const int band = std::min(26, out.rows);  // [px]
  cv::rectangle(out, cv::Rect(0, out.rows - band, out.cols, band), cv::Scalar(0, 0, 0), cv::FILLED);
  cv::putText(out, caption, cv::Point(8, out.rows - 8), cv::FONT_HERSHEY_SIMPLEX, 0.55, kCaptionColor, 1,
              cv::LINE_AA);
  return out;
}

MissionVideoWriter::MissionVideoWriter(const std::filesystem::path& path, cv::Size frame_size, double fps)
    : size_(frame_size) {
  if (frame_size.width <= 0 || frame_size.height <= 0) {
    throw InputError("camera video: the frame size must be positive, got " + std::to_string(frame_size.width) + " x " +
                     std::to_string(frame_size.height));
  }
  if (!std::isfinite(fps) || fps <= 0.0) {
    throw InputError("camera video: the frame rate must be > 0, got " + std::to_string(fps));
  }
  for (const char* codec : {"avc1", "mp4v"}) {
    const int fourcc = cv::VideoWriter::fourcc(codec[0], codec[1], codec[2], codec[3]);
    if (writer_.open(path.string(), cv::CAP_FFMPEG, fourcc, fps, frame_size, true)) {
      codec_ = codec;
      return;
    }
  }
  throw InputError("cannot write the video '" + path.string() +
                   "': this OpenCV has no FFmpeg encoder for H.264 (avc1) or MPEG-4 (mp4v), or the folder is not "
                   "writable; run without --video, or install OpenCV with FFmpeg (Debian: libopencv-videoio-dev)");
}

void MissionVideoWriter::write(const CameraFrame& frame) {
  if (frame.image.cols != size_.width || frame.image.rows != size_.height) {
    throw InputError("camera video: a frame of " + std::to_string(frame.image.cols) + " x " +
                     std::to_string(frame.image.rows) + " px in a video of " + std::to_string(size_.width) + " x " +
                     std::to_string(size_.height) + " px");
  }
  writer_.write(annotate_camera_frame(frame));
  ++frames_;
}

}  // namespace vsnav::report
