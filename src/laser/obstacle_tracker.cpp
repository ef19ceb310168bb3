#include "vsnav/laser/obstacle_tracker.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <numbers>
#include <string>
#include <tuple>

#include "vsnav/error.hpp"
#include "vsnav/laser/laser_parameters.hpp"

namespace vsnav::laser {

namespace {

// Returns a circle is fitted to (fewer: the centroid's rule), and how much larger than the half chord its radius
// may come out [m] (the returns' noise on a small body).
constexpr std::size_t kMinCirclePoints = 5;
constexpr double kFitSlack = 0.05;

// [m] a track's returns inside a wider cluster lie within its radius and this much of its prediction.
constexpr double kPartMargin = 0.1;

// [m] how far the cluster's points reach from its end points (beam order): its extent, up to a factor 2 for shapes
// whose farthest points are both inside, checked in one pass.
double extent(std::span<const Eigen::Vector2d> points) {
  double reach = 0.0;
  for (const Eigen::Vector2d& point : points) {
    reach = std::max({reach, (point - points.front()).norm(), (point - points.back()).norm()});
  }
  return reach;
}

// [m] the radius of a round body whose returns `points` are, around `centre`: their mean distance from it.
double body_radius(std::span<const Eigen::Vector2d> points, const Eigen::Vector2d& centre) {
  double sum = 0.0;
  for (const Eigen::Vector2d& point : points) {
    sum += (point - centre).norm();
  }
  return sum / static_cast<double>(points.size());
}

// How much of a new radius measurement a track's radius takes [1].
constexpr double kRadiusGain = 0.3;

// The free-space test: the share of a cluster's returns [1] that must have gone through free space, and how long [s]
// that evidence keeps a track moving-capable (twice as long keeps it moving).
constexpr double kCrossingShare = 0.3;
constexpr double kCrossingWindow = 1.0;

// [m] a beam returning this much nearer than a track's centre is stopped by something in front of it.
constexpr double kOcclusionSlack = 0.5;

// How many of `odom_points` the scan `laser_T_odom` took saw through (free space) by more than `margin` [m].
std::size_t seen_through(std::span<const Eigen::Vector2d> odom_points, const LaserScan& scan,
                         const geometry::Pose2& laser_T_odom, double margin) {
  return static_cast<std::size_t>(std::count_if(odom_points.begin(), odom_points.end(), [&](const Eigen::Vector2d& p) {
    return saw_through(scan, laser_T_odom * p, margin);
  }));
}

}  // namespace

void validate(const TrackingParams& params) { tracking_parameters().validate(params, "laser.tracking"); }

Eigen::Vector2d cluster_centre(std::span<const Eigen::Vector2d> points, const Eigen::Vector2d& viewpoint) {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& point : points) {
    centroid += point;
  }
  centroid /= static_cast<double>(points.size());
  const Eigen::Vector2d away = centroid - viewpoint;
  if (away.norm() == 0.0) {
    return centroid;
  }
  const double half_chord = 0.5 * (points.back() - points.front()).norm();
  if (points.size() >= kMinCirclePoints) {
    // Algebraic circle fit (Kåsa): x² + y² + a x + b y + c = 0 in least squares, about the centroid.
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    Eigen::Vector3d right = Eigen::Vector3d::Zero();
    for (const Eigen::Vector2d& point : points) {
      const Eigen::Vector2d p = point - centroid;
      const Eigen::Vector3d row(p.x(), p.y(), 1.0);
      normal += row * row.transpose();
      right -= row * p.squaredNorm();
    }
    const Eigen::Vector3d abc = normal.ldlt().solve(right);
    const Eigen::Vector2d centre = centroid - 0.5 * abc.head<2>();
    const double radius = std::sqrt(std::max(0.0, 0.25 * abc.head<2>().squaredNorm() - abc.z()));
    // A body round enough to fit: its centre beyond the returns, its radius about the half chord's.
    if (std::isfinite(radius) && (centre - centroid).dot(away) > 0.0 && radius < 1.5 * half_chord + kFitSlack) {
      return centre;
    }
  }
  // Flat or too few returns: returns evenly spaced across a round body lie π/4 of its radius nearer on average.
  return centroid + std::numbers::pi / 4.0 * half_chord * away.normalized();
}

ObstacleTracker::ObstacleTracker(const TrackingParams& params) : params_(params) { validate(params_); }

void ObstacleTracker::update(double stamp, const PointGroups& clusters, const Eigen::Vector2d& viewpoint,
                             const geometry::Pose2& odom_T_robot) {
  track(stamp, clusters, viewpoint, odom_T_robot, nullptr);
}

void ObstacleTracker::update(double stamp, const PointGroups& clusters, const Eigen::Vector2d& viewpoint,
                             const geometry::Pose2& odom_T_robot, const LaserScan& scan,
                             const geometry::Pose2& robot_T_laser) {
  check_stamp(stamp);
  scans_.push_front({stamp, scan, (odom_T_robot * robot_T_laser).inverse()});
  const double kept_for = params_.free_space_lag + std::max(params_.retire_after, params_.coast_unseen);
  while (scans_.size() > 1 && stamp - scans_.back().stamp > kept_for) {
    scans_.pop_back();
  }
  track(stamp, clusters, viewpoint, odom_T_robot, &scans_.front());
}

void ObstacleTracker::check_stamp(double stamp) const {
  if (stamp_ && !(stamp >= *stamp_)) {
    throw InputError("ObstacleTracker::update: scan stamped " + std::to_string(stamp) + " s after one stamped " +
                     std::to_string(*stamp_) + " s");
  }
}

void ObstacleTracker::track(double stamp, const PointGroups& clusters, const Eigen::Vector2d& viewpoint,
                            const geometry::Pose2& odom_T_robot, const KeptScan* scan) {
  check_stamp(stamp);
  const double dt = stamp_ ? stamp - *stamp_ : 0.0;
  stamp_ = stamp;
  for (Track& track : tracks_) {
    track.filter.predict(dt);
    track.cluster.reset();
  }
  std::vector<Eigen::Vector2d> centres(clusters.size());
  std::vector<double> radii(clusters.size(), 0.0);
  std::vector<bool> trackable(clusters.size(), false);
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    const std::span<const Eigen::Vector2d> points = clusters[c];
    trackable[c] = !points.empty() && extent(points) <= params_.max_extent;
    if (trackable[c]) {
      const Eigen::Vector2d centre = cluster_centre(points, viewpoint);
      centres[c] = odom_T_robot * centre;
      radii[c] = body_radius(points, centre);
    }
  }
  associate(centres, trackable);
  associate_within_structure(clusters, trackable, viewpoint, odom_T_robot, scan);
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    const auto of_cluster = [c](const Track& t) { return t.cluster == c; };
    auto track = std::find_if(tracks_.begin(), tracks_.end(), of_cluster);
    if (track != tracks_.end()) {
      track->radius += kRadiusGain * (radii[c] - track->radius);
    } else if (trackable[c]) {
      Track born{.id = next_id_++,
                 .filter = ConstantVelocityFilter(centres[c], params_.noise),
                 .last_seen = stamp,
                 .static_at = centres[c],
                 .cluster = c,
                 .radius = radii[c]};
      tracks_.push_back(std::move(born));
      track = std::prev(tracks_.end());
    } else {
      continue;
    }
    if (scan) {
      test_free_space(*track, clusters[c], odom_T_robot, *scan);
    }
  }
  std::erase_if(tracks_, [&](const Track& track) {
    const bool coasting =
        scan && track.moving && !sees(scan->scan, scan->laser_T_odom * track.filter.position(), kOcclusionSlack);
    return stamp - track.last_seen > (coasting ? std::max(params_.retire_after, params_.coast_unseen)
                                               : params_.retire_after);
  });
  for (Track& track : tracks_) {
    classify(track);
  }
}

// A confirmed track no cluster was associated with may be inside a wider one (a person brushing past a box or a wall
// merges with it): the returns of structure within its radius of its prediction that lie where the scan
// free_space_lag before saw through (the box's do not), if enough for a circle and within the gates, are its
// measurement; the cluster stays structure (Track::cluster stays empty). Only with scans.
void ObstacleTracker::associate_within_structure(const PointGroups& clusters, const std::vector<bool>& trackable,
                                                 const Eigen::Vector2d& viewpoint,
                                                 const geometry::Pose2& odom_T_robot, const KeptScan* scan) {
  const auto then = std::find_if(scans_.begin(), scans_.end(), [&](const KeptScan& kept) {
    return *stamp_ - kept.stamp >= params_.free_space_lag;
  });
  if (!scan || then == scans_.end()) {
    return;
  }
  const geometry::Pose2 robot_T_odom = odom_T_robot.inverse();
  const geometry::Pose2 then_T_robot = then->laser_T_odom * odom_T_robot;
  std::vector<Eigen::Vector2d> part;
  for (Track& track : tracks_) {
    if (!track.confirmed || track.cluster) {
      continue;
    }
    const Eigen::Vector2d predicted = robot_T_odom * track.filter.position();
    part.clear();
    for (std::size_t c = 0; c < clusters.size(); ++c) {
      if (trackable[c]) {
        continue;
      }
      for (const Eigen::Vector2d& point : clusters[c]) {
        if ((point - predicted).norm() <= track.radius + kPartMargin &&
            saw_through(then->scan, then_T_robot * point, params_.free_space_margin)) {
          part.push_back(point);
        }
      }
    }
    if (part.size() < kMinCirclePoints) {
      continue;
    }
    const Eigen::Vector2d centre = odom_T_robot * cluster_centre(part, viewpoint);
    if ((centre - track.filter.position()).norm() > params_.max_jump ||
        track.filter.mahalanobis(centre) > params_.gate) {
      continue;
    }
    track.filter.update(centre);
    track.last_seen = *stamp_;
    ++track.hits;
    test_free_space(track, part, odom_T_robot, *scan);
  }
}

// Every free_space_lag: whether the track's returns now lie where the scan of its earlier returns saw through, or
// its earlier returns where the scan `now` sees through; then its returns now become the earlier ones.
void ObstacleTracker::test_free_space(Track& track, std::span<const Eigen::Vector2d> robot_points,
                                      const geometry::Pose2& odom_T_robot, const KeptScan& now) const {
  if (!track.earlier_points.empty() && now.stamp - track.earlier_stamp < params_.free_space_lag) {
    return;
  }
  std::vector<Eigen::Vector2d> odom_points;
  odom_points.reserve(robot_points.size());
  for (const Eigen::Vector2d& point : robot_points) {
    odom_points.push_back(odom_T_robot * point);
  }
  const auto then = std::find_if(scans_.begin(), scans_.end(),
                                 [&](const KeptScan& kept) { return kept.stamp == track.earlier_stamp; });
  if (!track.earlier_points.empty() && then != scans_.end()) {
    const double entered = static_cast<double>(
        seen_through(odom_points, then->scan, then->laser_T_odom, params_.free_space_margin));
    const double vacated = static_cast<double>(
        seen_through(track.earlier_points, now.scan, now.laser_T_odom, params_.free_space_margin));
    if (entered >= kCrossingShare * static_cast<double>(odom_points.size()) ||
        vacated >= kCrossingShare * static_cast<double>(track.earlier_points.size())) {
      track.crossed_free_space = now.stamp;
    }
  }
  track.earlier_points = std::move(odom_points);
  track.earlier_stamp = now.stamp;
}

// One to one, nearest pairs first: every (track, cluster) pair within both gates, by Mahalanobis distance.
void ObstacleTracker::associate(const std::vector<Eigen::Vector2d>& centres, const std::vector<bool>& trackable) {
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;  // (distance, track, cluster)
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    for (std::size_t c = 0; c < centres.size(); ++c) {
      if (!trackable[c] || (centres[c] - tracks_[t].filter.position()).norm() > params_.max_jump) {
        continue;
      }
      const double distance = tracks_[t].filter.mahalanobis(centres[c]);
      if (distance <= params_.gate) {
        pairs.emplace_back(distance, t, c);
      }
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> cluster_taken(centres.size(), false);
  for (const auto& [distance, t, c] : pairs) {
    Track& track = tracks_[t];
    if (track.cluster || cluster_taken[c]) {
      continue;
    }
    track.filter.update(centres[c]);
    track.last_seen = *stamp_;
    ++track.hits;
    track.cluster = c;
    cluster_taken[c] = true;
  }
}

void ObstacleTracker::classify(Track& track) const {
  track.confirmed = track.hits >= params_.confirm_hits;
  const double speed = track.filter.velocity().norm();
  const double gone = (track.filter.position() - track.static_at).norm();
  // With scans, only a track whose returns go through free space moves; one seen not doing so for a while stops.
  const double since_crossing = track.crossed_free_space ? *stamp_ - *track.crossed_free_space
                                                         : std::numeric_limits<double>::infinity();
  const bool may_move = scans_.empty() || since_crossing <= kCrossingWindow;
  const bool stopped_crossing = !scans_.empty() && track.cluster && since_crossing > 2.0 * kCrossingWindow;
  if (track.confirmed && speed > params_.moving_speed && gone > params_.moving_distance && may_move) {
    track.moving = true;
  } else if (track.moving && (speed < 0.5 * params_.moving_speed || stopped_crossing)) {
    track.moving = false;
    track.static_at = track.filter.position();  // it stopped here
  }
}

std::optional<std::size_t> ObstacleTracker::track_of_cluster(std::size_t cluster) const {
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    if (tracks_[t].cluster == cluster) {
      return t;
    }
  }
  return std::nullopt;
}

}  // namespace vsnav::laser
