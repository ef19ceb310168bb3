#include "vsnav/navigation/route_teacher.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "vsnav/error.hpp"
#include "vsnav/navigation/navigation_parameters.hpp"
#include "vsnav/vision/poster_quad.hpp"

namespace vsnav::navigation {

namespace {

// [px] grey frame round a landmark's picture: the tracker wants the corners inside its reference image.
constexpr int kPictureBorderPx = 4;

// The landmark's picture scaled to at most `size_px` on its longer side inside a frame of its mean grey, and its
// corners there: the picture's outer edges, half a pixel outside its first and last pixel centres (the renderer's
// pixel-centre convention, which cv::resize keeps).
std::pair<cv::Mat, vision::Quad> landmark_reference(const cv::Mat& picture, int size_px) {
  const double scale = std::min(1.0, static_cast<double>(size_px) / std::max(picture.cols, picture.rows));
  cv::Mat scaled = picture;
  if (scale < 1.0) {
    cv::resize(picture, scaled,
               cv::Size(std::max(1, static_cast<int>(std::lround(picture.cols * scale))),
                        std::max(1, static_cast<int>(std::lround(picture.rows * scale)))),
               0.0, 0.0, cv::INTER_AREA);
  }
  cv::Mat framed;
  cv::copyMakeBorder(scaled, framed, kPictureBorderPx, kPictureBorderPx, kPictureBorderPx, kPictureBorderPx,
                     cv::BORDER_CONSTANT, cv::mean(scaled));
  const double left = kPictureBorderPx - 0.5;
  const double right = kPictureBorderPx + scaled.cols - 0.5;
  const double top = kPictureBorderPx - 0.5;
  const double bottom = kPictureBorderPx + scaled.rows - 0.5;
  return {framed, vision::Quad{Eigen::Vector2d(left, top), Eigen::Vector2d(right, top), Eigen::Vector2d(right, bottom),
                               Eigen::Vector2d(left, bottom)}};
}

void check_landmark(const TeachLandmark& landmark, std::size_t index) {
  const std::string what = "teach landmark " + std::to_string(index) + " ('" + landmark.name + "')";
  if (landmark.name.empty()) {
    throw InputError("teach landmark " + std::to_string(index) + " has no name");
  }
  if (landmark.image.empty() || landmark.image.type() != CV_8UC1) {
    throw InputError(what + ": its picture must be a non-empty 8-bit grey image");
  }
  if (landmark.size && !(std::isfinite(landmark.size->x()) && std::isfinite(landmark.size->y()) &&
                         landmark.size->x() > 0.0 && landmark.size->y() > 0.0)) {
    throw InputError(what + ": its size must be two positive lengths [m]");
  }
}

}  // namespace

const char* to_string(KeyViewCause cause) {
  switch (cause) {
    case KeyViewCause::grown:
      return "grown";
    case KeyViewCause::leaving:
      return "leaving";
    case KeyViewCause::replaced:
      return "replaced";
    case KeyViewCause::end:
      return "end";
  }
  return "unknown";
}

void validate(const TeachParams& params, const std::string& key_path) { teach_parameters().validate(params, key_path); }

RouteTeacher::RouteTeacher(std::vector<TeachLandmark> landmarks, const geometry::PinholeCamera& camera,
                           const TeachParams& params, const vision::LandmarkTrackerParams& tracker)
    : landmarks_(std::move(landmarks)), camera_(camera), params_(params) {
  validate(params_);
  if (landmarks_.empty()) {
    throw InputError("a route is taught from one landmark or more: none was given");
  }
  const vision::PlanarCamera planar{camera_.K(), 0.0};
  for (std::size_t i = 0; i < landmarks_.size(); ++i) {
    check_landmark(landmarks_[i], i);
    auto [reference, corners] = landmark_reference(landmarks_[i].image, params_.landmark_image_size_px);
    try {
      trackers_.emplace_back(reference, corners, tracker, planar);
    } catch (const InputError& e) {
      throw InputError("teach landmark " + std::to_string(i) + " ('" + landmarks_[i].name +
                       "') cannot be learnt: " + e.what());
    }
    landmark_corners_.push_back(corners);
  }
}

bool RouteTeacher::usable(const vision::Quad& corners) const {
  for (const Eigen::Vector2d& corner : corners) {
    if (!camera_.in_image(corner, params_.border_margin_px)) {
      return false;
    }
  }
  return std::abs(vision::signed_area(corners)) >= params_.min_area_px;
}

std::vector<RouteTeacher::Sighting> RouteTeacher::look(const cv::Mat& image) {
  std::vector<Sighting> sightings;
  for (std::size_t i = 0; i < trackers_.size(); ++i) {
    const vision::LandmarkObservation observation = trackers_[i].update(image);
    if (observation.status != vision::LandmarkStatus::lost && usable(observation.corners)) {
      sightings.push_back({i, observation.corners, std::abs(vision::signed_area(observation.corners))});
    }
  }
  return sightings;
}

void RouteTeacher::record(const GoodImage& good, KeyViewCause cause) {
  // A leg shorter than the pass tolerance is no leg: a key view right after the previous one replaces it, and one
  // right at the start (a landmark leaving the view as the drive turns away) is left out, unless it is the end.
  const auto near = [&](const geometry::Pose2& odom_T_other) {
    return (good.odom_T_robot.translation() - odom_T_other.translation()).norm() < params_.min_spacing_m;
  };
  if (!taught_.empty() && near(taught_.back().odom_T_robot)) {
    taught_.pop_back();
    key_views_.pop_back();
  } else if (taught_.empty() && cause != KeyViewCause::end && near(*odom_T_start_)) {
    return;
  }
  const geometry::Pose2& odom_T_previous = taught_.empty() ? *odom_T_start_ : taught_.back().odom_T_robot;
  const TeachLandmark& landmark = landmarks_[good.sighting.landmark];
  KeyView key;
  key.landmark = landmark.name;
  key.reference_image = good.image;
  key.reference_corners = good.sighting.corners;
  key.landmark_size = landmark.size;
  key.previous_T_key = geometry::between(odom_T_previous, good.odom_T_robot);
  key_views_.push_back(std::move(key));
  taught_.push_back({good.image_index, cause, good.odom_T_robot, good.sighting.area_px});
}

void RouteTeacher::take_current(const std::vector<Sighting>& sightings, const cv::Mat& image,
                                const geometry::Pose2& odom_T_robot) {
  const auto largest = std::max_element(sightings.begin(), sightings.end(),
                                        [](const Sighting& a, const Sighting& b) { return a.area_px < b.area_px; });
  if (largest == sightings.end()) {
    current_.reset();
    return;
  }
  current_ = GoodImage{image.clone(), *largest, images_ - 1, odom_T_robot};
  here_ = {*current_};
  area_at_key_ = largest->area_px;
}

const RouteTeacher::GoodImage& RouteTeacher::most_inside() const {
  // [px] how far the landmark's nearest corner is from the image's border
  const auto inside = [&](const GoodImage& good) {
    double least = INFINITY;
    for (const Eigen::Vector2d& corner : good.sighting.corners) {
      least = std::min({least, corner.x() + 0.5, camera_.width() - 0.5 - corner.x(), corner.y() + 0.5,
                        camera_.height() - 0.5 - corner.y()});
    }
    return least;
  };
  return *std::max_element(here_.begin(), here_.end(),
                           [&](const GoodImage& a, const GoodImage& b) { return inside(a) < inside(b); });
}

void RouteTeacher::step(const std::vector<Sighting>& sightings, const cv::Mat& image,
                        const geometry::Pose2& odom_T_robot) {
  if (!current_) {
    take_current(sightings, image, odom_T_robot);
    return;
  }
  const auto current = std::find_if(sightings.begin(), sightings.end(),
                                    [&](const Sighting& s) { return s.landmark == current_->sighting.landmark; });
  if (current == sightings.end()) {
    record(most_inside(), KeyViewCause::leaving);
    take_current(sightings, image, odom_T_robot);
    return;
  }
  const GoodImage now{image.clone(), *current, images_ - 1, odom_T_robot};
  const bool replaced = std::any_of(sightings.begin(), sightings.end(), [&](const Sighting& s) {
    return s.landmark != current->landmark && s.area_px > params_.switch_ratio * current->area_px;
  });
  if (replaced) {
    record(now, KeyViewCause::replaced);
    take_current(sightings, image, odom_T_robot);
    return;
  }
  current_ = now;
  here_.push_back(now);
  std::erase_if(here_, [&](const GoodImage& good) {
    return (good.odom_T_robot.translation() - now.odom_T_robot.translation()).norm() > params_.min_spacing_m;
  });
  if (current->area_px >= params_.area_growth * area_at_key_) {
    record(now, KeyViewCause::grown);
    area_at_key_ = current->area_px;
  }
}

void RouteTeacher::add_image(const cv::Mat& image, const geometry::Pose2& odom_T_robot) {
  if (image.empty() || image.type() != CV_8UC1 || image.cols != camera_.width() || image.rows != camera_.height()) {
    throw InputError("a teach image must be 8-bit grey and " + std::to_string(camera_.width()) + "×" +
                     std::to_string(camera_.height()) + " px, the camera's size");
  }
  if (!odom_T_start_) {
    odom_T_start_ = odom_T_robot;
  }
  ++images_;
  last_image_ = image;
  last_odom_T_robot_ = odom_T_robot;
  last_image_looked_at_ = (images_ - 1) % params_.look_every == 0;
  if (last_image_looked_at_) {
    step(look(image), image, odom_T_robot);
  }
}

Route RouteTeacher::finish() {
  if (images_ > 0 && !last_image_looked_at_) {
    const cv::Mat image = last_image_.clone();
    step(look(image), image, last_odom_T_robot_);
    last_image_looked_at_ = true;
  }
  if (current_) {
    record(*current_, KeyViewCause::end);
    current_.reset();
  }
  if (key_views_.empty()) {
    throw InputError("the teach drive saw no landmark wholly in view (" + format_number(params_.border_margin_px) +
                     " px inside the border) and at least teach.min_area_px = " + format_number(params_.min_area_px) +
                     " px² large: no key view");
  }
  if (key_views_.size() < 2) {
    throw InputError("the teach drive gave one key view only (of '" + key_views_.front().landmark +
                     "'): a route needs two or more; for one goal, run a single mission to it");
  }
  Route route;
  route.key_views = key_views_;
  validate(route);
  return route;
}

}  // namespace vsnav::navigation
