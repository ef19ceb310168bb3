#include "vsnav/laser/obstacle_tracker.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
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

// [m] how far the cluster's points reach from its end points (beam order): its extent, up to a factor 2 for shapes
// whose farthest points are both inside, checked in one pass.
double extent(std::span<const Eigen::Vector2d> points) {
  double reach = 0.0;
  for (const Eigen::Vector2d& point : points) {
    reach = std::max({reach, (point - points.front()).norm(), (point - points.back()).norm()});
  }
  return reach;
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
  if (stamp_ && !(stamp >= *stamp_)) {
    throw InputError("ObstacleTracker::update: scan stamped " + std::to_string(stamp) + " s after one stamped " +
                     std::to_string(*stamp_) + " s");
  }
  const double dt = stamp_ ? stamp - *stamp_ : 0.0;
  stamp_ = stamp;
  for (Track& track : tracks_) {
    track.filter.predict(dt);
    track.cluster.reset();
  }
  std::vector<Eigen::Vector2d> centres(clusters.size());
  std::vector<bool> trackable(clusters.size(), false);
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    const std::span<const Eigen::Vector2d> points = clusters[c];
    trackable[c] = !points.empty() && extent(points) <= params_.max_extent;
    if (trackable[c]) {
      centres[c] = odom_T_robot * cluster_centre(points, viewpoint);
    }
  }
  associate(centres, trackable);
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    const bool taken = std::any_of(tracks_.begin(), tracks_.end(), [&](const Track& t) { return t.cluster == c; });
    if (trackable[c] && !taken) {
      Track born{next_id_++, ConstantVelocityFilter(centres[c], params_.noise), stamp, 1, false, false, centres[c], c};
      tracks_.push_back(born);
    }
  }
  std::erase_if(tracks_, [&](const Track& track) { return stamp - track.last_seen > params_.retire_after; });
  for (Track& track : tracks_) {
    classify(track);
  }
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
  if (track.confirmed && speed > params_.moving_speed && gone > params_.moving_distance) {
    track.moving = true;
  } else if (track.moving && speed < 0.5 * params_.moving_speed) {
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
