#pragma once

// Moving obstacles in the laser (issue #23): the clusters of successive scans associated into tracks, one
// constant-velocity Kalman filter each, so that people walking can be predicted. Tracks live in the odometry frame
// (fixed while the robot moves). A cluster wider than a person (a wall, a long box) is structure, not tracked: it is
// static. A track is born from a cluster no track takes, confirmed after a few associations, retired when no
// cluster has been associated with it for a while, and classified moving or static by its estimated speed and how far
// it has gone, with hysteresis.

#include <Eigen/Core>
#include <cstddef>
#include <deque>
#include <optional>
#include <span>
#include <vector>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/laser/constant_velocity_filter.hpp"
#include "vsnav/laser/laser_scan.hpp"
#include "vsnav/laser/point_groups.hpp"

namespace vsnav::laser {

struct TrackingParams {
  double max_extent = 1.0;       //!< [m] a cluster reaching farther from its end points is structure, > 0
  double gate = 3.0;             //!< [1] Mahalanobis distance within which a cluster may be a track's, > 0
  double max_jump = 0.8;         //!< [m] and the Euclidean distance from the track's predicted position, > 0
  int confirm_hits = 3;          //!< [1] associations that confirm a track, ≥ 1
  double retire_after = 0.6;     //!< [s] without an association, a track is retired, > 0
  double moving_speed = 0.3;     //!< [m/s] a confirmed track faster than this is moving; under half of it static, > 0
  /// [m] and only once this far from where it was born or last stopped (a box's centre estimate jitters as the
  /// robot's view of its faces changes), > 0
  double moving_distance = 0.4;
  /// [s] a moving track the laser cannot see (out of its field of view, or behind a nearer obstacle) is predicted
  /// this long before it is retired: a person walking round the robot's back, > 0
  double coast_unseen = 1.5;
  /// [s] with scans, a track is moving only where its returns now lie where a scan this long before saw free
  /// space, or where they lay then is seen through now (a box's centre estimate slides as the robot's view of its
  /// faces changes; its returns stay on its faces), > 0
  double free_space_lag = 0.3;
  double free_space_margin = 0.15;  //!< [m] … by more than this, > 0
  ConstantVelocityNoise noise;   //!< the filters' noise
};

/// Throws ConfigError (`laser.tracking.<name>`) for a value out of its range.
void validate(const TrackingParams& params);

/// One tracked obstacle.
struct Track {
  int id = 0;                                      //!< unique for the tracker's life, from 1
  ConstantVelocityFilter filter;                   //!< position and velocity, odometry frame [m, m/s]
  double last_seen = 0.0;                          //!< [s] stamp of its last association
  int hits = 1;                                    //!< [1] associations, its birth included
  bool confirmed = false;                          //!< hits ≥ confirm_hits
  bool moving = false;                             //!< classified moving (confirmed, fast and far enough)
  Eigen::Vector2d static_at = Eigen::Vector2d::Zero();  //!< [m] where it was born or last stopped
  std::optional<std::size_t> cluster;              //!< the cluster of the last scan associated with it
  double radius = 0.0;                             //!< [m] the body's, as its clusters show it
  /// [s] when its returns last showed it going through free space (scans given); nothing before
  std::optional<double> crossed_free_space{};
  std::vector<Eigen::Vector2d> earlier_points{};  //!< [m] its returns free_space_lag or more ago, odometry frame
  double earlier_stamp = 0.0;                   //!< [s] theirs
};

/// [m] where the centre of the obstacle a small cluster sees is, taking it for a round body seen from `viewpoint`:
/// the centre of the circle fitted to its returns, or, for a cluster too flat or too small for a circle, its
/// centroid moved away from the viewpoint by π/4 of half its chord (where returns evenly spaced across a round
/// body lie on average). `points` not empty.
Eigen::Vector2d cluster_centre(std::span<const Eigen::Vector2d> points, const Eigen::Vector2d& viewpoint);

class ObstacleTracker {
 public:
  /// Validates the parameters (ConfigError).
  explicit ObstacleTracker(const TrackingParams& params = {});

  /// Takes the clusters of the scan stamped `stamp` [s] (points in the robot frame, seen from `viewpoint`, the
  /// laser's position in it) with the robot at `odom_T_robot`: predicts every track to the stamp, associates the
  /// clusters no wider than max_extent with the tracks one to one (nearest pairs first, within the gates), updates
  /// the associated tracks, gives each cluster left a new track, retires the tracks unseen for retire_after and
  /// classifies the rest. Throws InputError for a stamp before the previous one.
  void update(double stamp, const PointGroups& clusters, const Eigen::Vector2d& viewpoint,
              const geometry::Pose2& odom_T_robot);

  /// The same with the scan the clusters come from, the laser at `robot_T_laser`: a track is moving only once its
  /// returns go through free space (free_space_lag), and a moving track the scan cannot see is retired only after
  /// coast_unseen.
  void update(double stamp, const PointGroups& clusters, const Eigen::Vector2d& viewpoint,
              const geometry::Pose2& odom_T_robot, const LaserScan& scan, const geometry::Pose2& robot_T_laser);

  /// The live tracks, oldest first.
  const std::vector<Track>& tracks() const { return tracks_; }
  /// The index in tracks() of the track cluster `cluster` of the last update was associated with or gave birth to;
  /// nothing for a cluster that is structure.
  std::optional<std::size_t> track_of_cluster(std::size_t cluster) const;

 private:
  // A scan kept for the free-space test, with the laser's pose when it was taken.
  struct KeptScan {
    double stamp;  // [s] the update's
    LaserScan scan;
    geometry::Pose2 laser_T_odom;
  };

  void check_stamp(double stamp) const;
  void track(double stamp, const PointGroups& clusters, const Eigen::Vector2d& viewpoint,
             const geometry::Pose2& odom_T_robot, const KeptScan* scan);
  void associate(const std::vector<Eigen::Vector2d>& centres, const std::vector<bool>& trackable);
  void associate_within_structure(const PointGroups& clusters, const std::vector<bool>& trackable,
                                  const Eigen::Vector2d& viewpoint, const geometry::Pose2& odom_T_robot,
                                  const KeptScan* scan);
  void test_free_space(Track& track, std::span<const Eigen::Vector2d> robot_points, const geometry::Pose2& odom_T_robot,
                       const KeptScan& now) const;
  void classify(Track& track) const;

  TrackingParams params_;
  std::vector<Track> tracks_;
  std::deque<KeptScan> scans_;  // the scans given, newest first, as long as a test may need them
  std::optional<double> stamp_;
  int next_id_ = 1;
};

}  // namespace vsnav::laser
