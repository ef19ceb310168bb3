// vsnav track REF --corners x1,y1,...,x4,y4 (--video FILE | --frames GLOB) [--out FILE.csv]
// Follows the poster outlined by --corners in REF through a video or an image sequence: detection, ESM
// tracking, re-detection when the track is lost. One CSV row per frame: index, the four corners, status
// (tracked / redetected / lost) and the time spent on the frame.

#include <glob.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <opencv2/videoio.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "corners_option.hpp"
#include "vsnav/error.hpp"
#include "vsnav/vision/image_io.hpp"
#include "vsnav/vision/landmark_tracker.hpp"

namespace vsnav::cli {
namespace {

struct TrackOptions {
  std::string ref_path;
  std::string corners;
  std::string video;
  std::string frames;
  std::string out;
  std::string features = "orb";
};

std::vector<std::string> expand_glob(const std::string& pattern) {
  glob_t matches{};
  const int status = ::glob(pattern.c_str(), 0, nullptr, &matches);
  std::vector<std::string> paths;
  if (status == 0) {
    for (std::size_t i = 0; i < matches.gl_pathc; ++i) {
      paths.emplace_back(matches.gl_pathv[i]);
    }
  }
  globfree(&matches);
  if (paths.empty()) {
    throw InputError("--frames '" + pattern + "' matches no file (quote the pattern so that the shell does not expand it)");
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

// Frames one at a time from a video or a sorted list of image files.
class FrameSource {
 public:
  explicit FrameSource(const TrackOptions& o) {
    if (!o.video.empty()) {
      // Checked first: OpenCV would probe its camera backends for a name that is no file (and libusb leaks there).
      if (!std::filesystem::is_regular_file(o.video)) {
        throw InputError("--video '" + o.video + "' cannot be opened (no such file)");
      }
      if (!capture_.open(o.video) || !capture_.isOpened()) {
        throw InputError("--video '" + o.video + "' cannot be opened (missing, or a format OpenCV cannot decode)");
      }
    } else {
      paths_ = expand_glob(o.frames);
    }
  }

  // The next frame in grey, or an empty Mat at the end.
  cv::Mat next() {
    if (capture_.isOpened()) {
      cv::Mat frame;
      if (!capture_.read(frame) || frame.empty()) {
        return {};
      }
      return vision::to_grey(frame);
    }
    if (index_ >= paths_.size()) {
      return {};
    }
    return vision::load_grey_image(paths_[index_++]);
  }

 private:
  cv::VideoCapture capture_;
  std::vector<std::string> paths_;
  std::size_t index_ = 0;
};

int run_track(const TrackOptions& o) {
  if (o.video.empty() == o.frames.empty()) {
    throw InputError("give exactly one of --video FILE or --frames GLOB");
  }
  const vision::Quad ref_corners = parse_corners(o.corners);
  const cv::Mat reference = vision::load_grey_image(o.ref_path);
  vision::LandmarkTrackerParams params;
  params.detector.features = o.features;
  vision::LandmarkTracker tracker(reference, ref_corners, params);
  FrameSource source(o);

  std::ofstream file;
  if (!o.out.empty()) {
    file.open(o.out);
    if (!file) {
      throw InputError("--out '" + o.out + "' cannot be written");
    }
  }
  std::ostream& csv = o.out.empty() ? std::cout : file;
  csv << "frame,x1,y1,x2,y2,x3,y3,x4,y4,status,time_ms\n";
  int frames = 0;
  int counts[3] = {0, 0, 0};
  double total_ms = 0.0;
  double worst_ms = 0.0;
  for (cv::Mat frame = source.next(); !frame.empty(); frame = source.next()) {
    const auto start = std::chrono::steady_clock::now();
    const vision::LandmarkObservation seen = tracker.update(frame);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    csv << frames;
    for (const Eigen::Vector2d& c : seen.corners) {
      if (seen.status == vision::LandmarkStatus::lost) {
        csv << ",,";
      } else {
        csv << "," << c.x() << "," << c.y();
      }
    }
    csv << "," << vision::to_string(seen.status) << "," << ms << "\n";
    ++counts[static_cast<int>(seen.status)];
    ++frames;
    total_ms += ms;
    worst_ms = std::max(worst_ms, ms);
  }
  if (frames == 0) {
    throw InputError("the video has no frames");
  }
  std::cerr << "vsnav track: " << frames << " frames: " << counts[0] << " tracked, " << counts[1] << " redetected, "
            << counts[2] << " lost; time per frame " << total_ms / frames << " ms mean, " << worst_ms << " ms max"
            << (o.out.empty() ? "" : "; written to " + o.out) << "\n";
  return kExitSuccess;
}

}  // namespace

void add_track_command(CLI::App& app, Dispatch& dispatch) {
  auto options = std::make_shared<TrackOptions>();
  CLI::App* command = app.add_subcommand(
      "track",
      "Follow a poster through a video or an image sequence: detect it, track it with ESM, detect it again "
      "when the track is lost. Writes one CSV row per frame: frame, x1..y4 (the poster's corners, empty when "
      "lost), status (tracked, redetected, lost), time_ms.");
  command->add_option("REF", options->ref_path, "reference image of the poster")->required();
  command->add_option("--corners", options->corners, "the poster's corners in REF [px]: x1,y1,x2,y2,x3,y3,x4,y4, in order around it")
      ->required();
  command->add_option("--video", options->video, "video file to track in");
  command->add_option("--frames", options->frames, "image files to track in, a glob pattern in quotes (sorted by name)");
  command->add_option("--out", options->out, "CSV file to write (default: standard output)");
  command->add_option("--features", options->features, "detector/descriptor for (re-)detection")->capture_default_str();
  on_selected(*command, dispatch, options, [](const TrackOptions& o) { return run_track(o); });
}

}  // namespace vsnav::cli
