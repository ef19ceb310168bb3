#pragma once

// Teaching a route (docs/navigation.md, "Teaching a route"): the camera's images and the odometry of a drive along
// the route, and the landmarks that hang along it (each a picture of itself: the printed poster's image), become
// the route's key views. Every landmark is looked for in the images with the robot's own tracker; the current
// landmark is the largest one wholly in view. A key view is recorded when the current landmark's image has grown
// to area_growth times its area at its previous key view, when it is about to leave the view (of its good images
// at the last one's place, the one that shows it farthest inside the image), or when another landmark becomes larger
// than it; the drive's end is the last key view, the goal.

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <vector>

#include "vsnav/geometry/pinhole_camera.hpp"
#include "vsnav/geometry/pose2.hpp"
#include "vsnav/navigation/route.hpp"
#include "vsnav/vision/landmark_tracker.hpp"

namespace vsnav::navigation {

struct TeachParams {
  /// [1] a landmark's image grown to this many times its area at its previous key view gives a new key view
  /// (4: the distance halved), in (1, 1000]
  double area_growth = 4.0;
  /// [px] a landmark with a corner closer than this to the image's border is about to leave the view, ≥ 0
  double border_margin_px = 16.0;
  /// [px²] a landmark's image smaller than this is not used: PnP from farther puts the key view too far aside, > 0
  double min_area_px = 9000.0;
  /// [1] another landmark becomes the current one when it is this many times larger than it, ≥ 1 (hysteresis)
  double switch_ratio = 1.2;
  int look_every = 3;  //!< [1] images between two looks for the landmarks (the last image is always looked at), ≥ 1
  /// [m] a key view taught closer than this to the previous one replaces it, and one this close to the start is
  /// left out (by odometry), ≥ 0
  double min_spacing_m = 0.3;
  /// [px] a landmark's picture is scaled down to at most this on its longer side before the tracker learns it
  /// (a key view seldom shows it larger), ≥ 32
  int landmark_image_size_px = 400;
};

/// Throws ConfigError naming the field (`teach.area_growth`; navigation_parameters.hpp's table).
void validate(const TeachParams& params, const std::string& key_path = "teach");

/// A landmark to look for: its picture (8-bit grey, the whole image is the landmark) and, when known, its size.
struct TeachLandmark {
  std::string name;
  cv::Mat image;
  std::optional<Eigen::Vector2d> size;  //!< [m] width and height
};

/// Why a key view was recorded (for the teach's summary and map).
enum class KeyViewCause {
  grown,     //!< the landmark's image grew to area_growth times its area at the previous key view
  leaving,   //!< the landmark was about to leave the view (its best good image at the last one's place)
  replaced,  //!< another landmark became the largest in view
  end,       //!< the end of the drive: the goal
};

/// "grown", "leaving", "replaced", "end".
const char* to_string(KeyViewCause cause);

/// What the teacher knows of a key view beyond the route: the image it came from and why.
struct TaughtKeyView {
  int image_index = 0;  //!< [1] which of the images given to add_image (from 0)
  KeyViewCause cause = KeyViewCause::end;
  geometry::Pose2 odom_T_robot;  //!< the odometry at that image
  double area_px = 0.0;          //!< [px²] the landmark's image there
};

class RouteTeacher {
 public:
  /// Throws InputError for no landmark, a landmark without a name, with an empty or non-grey image or a size
  /// that is not two positive lengths, or one the tracker cannot learn (no texture); ConfigError for params.
  /// `tracker`: the robot's (navigator `tracker.*`), which the repeat will use on the key views.
  RouteTeacher(std::vector<TeachLandmark> landmarks, const geometry::PinholeCamera& camera,
               const TeachParams& params = {}, const vision::LandmarkTrackerParams& tracker = {});

  /// The next image of the drive (8-bit grey, the camera's size) with the odometry when it was taken.
  void add_image(const cv::Mat& image, const geometry::Pose2& odom_T_robot);

  /// Ends the drive: the last image is looked at, and the current landmark's last good image is the goal. The
  /// route's first relative pose is from the odometry of the first image. Throws InputError when no landmark was
  /// ever usable (the drive saw none large and wholly in view), or the route would have one key view only
  /// (nothing to repeat but a single mission: give it as one).
  Route finish();

  /// The key views recorded so far, in order (finish adds the goal).
  const std::vector<TaughtKeyView>& taught() const { return taught_; }

 private:
  struct Sighting {
    std::size_t landmark = 0;
    vision::Quad corners{};
    double area_px = 0.0;
  };
  // The last image in which the current landmark was usable.
  struct GoodImage {
    cv::Mat image;
    Sighting sighting;
    int image_index = 0;
    geometry::Pose2 odom_T_robot;
  };

  std::vector<Sighting> look(const cv::Mat& image);
  bool usable(const vision::Quad& corners) const;
  void record(const GoodImage& good, KeyViewCause cause);
  void take_current(const std::vector<Sighting>& sightings, const cv::Mat& image, const geometry::Pose2& odom_T_robot);
  void step(const std::vector<Sighting>& sightings, const cv::Mat& image, const geometry::Pose2& odom_T_robot);

  std::vector<TeachLandmark> landmarks_;
  std::vector<vision::LandmarkTracker> trackers_;
  std::vector<vision::Quad> landmark_corners_;  // [px] each landmark in its scaled picture
  geometry::PinholeCamera camera_;
  TeachParams params_;
  int images_ = 0;
  std::optional<geometry::Pose2> odom_T_start_;
  // The image of `here_` with the landmark farthest inside the image.
  const GoodImage& most_inside() const;

  std::optional<GoodImage> current_;  // the current landmark's last good image
  // Its good images taken within min_spacing_m of the last one: a turn in place away from the landmark keeps the
  // one that shows it best, not the last, at the image's border.
  std::vector<GoodImage> here_;
  double area_at_key_ = 0.0;          // [px²] the current landmark's image at its previous key view (or when taken)
  cv::Mat last_image_;
  geometry::Pose2 last_odom_T_robot_;
  bool last_image_looked_at_ = false;
  std::vector<TaughtKeyView> taught_;
  std::vector<KeyView> key_views_;  // the route so far, each previous_T_key from the odometry
};

}  // namespace vsnav::navigation
