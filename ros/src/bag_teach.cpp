// teach_from_bag (bag_files.hpp): a route taught from a recorded drive, on the reader of bag_io.hpp.

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include "vsnav/error.hpp"
#include "vsnav/navigation/route_folder.hpp"
#include "vsnav/vision/image_io.hpp"
#include "vsnav_ros/bag_files.hpp"

namespace vsnav::ros_adapter {

namespace {

// The landmarks of a folder: every image file in it, in name order, named by its stem, each of its size in the
// folder's sizes.yaml, else of `size`.
std::vector<navigation::TeachLandmark> folder_landmarks(const std::filesystem::path& folder,
                                                        const std::optional<Eigen::Vector2d>& size) {
  const std::set<std::string> extensions{".png", ".jpg", ".jpeg", ".pgm", ".bmp", ".tif", ".tiff"};
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error)) {
    throw InputError("--landmarks: '" + folder.string() + "' is not a folder (of the landmarks' image files)");
  }
  std::vector<std::filesystem::path> files;
  for (const std::filesystem::directory_entry& entry : std::filesystem::directory_iterator(folder)) {
    std::string extension = entry.path().extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (entry.is_regular_file() && extensions.count(extension) > 0) {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    throw InputError("--landmarks: '" + folder.string() + "' holds no image file (.png, .jpg, ...): one per landmark");
  }
  std::map<std::string, Eigen::Vector2d> sizes;
  if (const std::filesystem::path file = folder / navigation::kLandmarkSizesFileName; std::filesystem::exists(file)) {
    sizes = navigation::load_landmark_sizes(file);
  }
  std::vector<navigation::TeachLandmark> landmarks;
  for (const std::filesystem::path& file : files) {
    const std::string name = file.stem().string();
    const auto known = sizes.find(name);
    landmarks.push_back({name, vision::load_grey_image(file.string()),
                         known != sizes.end() ? std::optional<Eigen::Vector2d>(known->second) : size});
    if (known != sizes.end()) {
      sizes.erase(known);
    }
  }
  if (!sizes.empty()) {
    throw ConfigError(sizes.begin()->first, "no image file of this landmark in '" + folder.string() + "' (in " +
                                                (folder / navigation::kLandmarkSizesFileName).string() + ")");
  }
  return landmarks;
}

}  // namespace

BagTeachResult teach_from_bag(const BagTeachOptions& options) {
  if (!std::filesystem::is_regular_file(options.bag)) {
    throw InputError("teach: no bag file '" + options.bag.string() + "'");
  }
  std::vector<navigation::TeachLandmark> landmarks = folder_landmarks(options.landmarks, options.landmark_size);
  BagTeachResult result;
  for (const navigation::TeachLandmark& landmark : landmarks) {
    result.landmarks.push_back(landmark.name);
  }
  const BagContents contents = read_bag_contents(options.bag, options.topics);
  if (!contents.camera) {
    throw InputError("teach: '" + options.bag.string() + "' has no camera_info on " + options.topics.camera_info);
  }
  navigation::RouteTeacher teacher(std::move(landmarks), *contents.camera, options.config.teach,
                                   options.config.tracker);
  std::optional<geometry::Pose2> odom_T_robot;  // the latest odometry before the image
  for_each_sensor_message(options.bag, options.topics, [&](const BagSensorMessage& message) {
    if (message.kind == BagSensorMessage::Kind::odometry) {
      odom_T_robot = message.odometry.odom_T_robot;
    } else if (message.kind == BagSensorMessage::Kind::image && odom_T_robot) {
      teacher.add_image(message.image, *odom_T_robot);
      result.drive.push_back(*odom_T_robot);
      ++result.images;
    }
    return true;
  });
  if (result.images == 0) {
    throw InputError("teach: '" + options.bag.string() + "' has no image on " + options.topics.image +
                     " after odometry on " + options.topics.odom);
  }
  result.route = teacher.finish();
  result.taught = teacher.taught();
  return result;
}

}  // namespace vsnav::ros_adapter
