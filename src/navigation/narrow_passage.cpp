#include "vsnav/navigation/narrow_passage.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <span>
#include <utility>
#include <vector>

#include "vsnav/geometry/angle.hpp"

namespace vsnav::navigation {

namespace {

// cos 60°: the cone round the direction from the avoided obstacle's nearest point to the robot in which the other
// side of the passage is looked for. It takes in a door's other jamb from 0.85 m before a door 1 m wide, and leaves
// out what is beside the obstacle rather than across from it.
constexpr double kAcrossCosine = 0.5;

// [m] a candidate across from the avoided point is another side only if it is this far from every point of the
// avoided obstacle (a remembered one: of every obstacle the scan shows), and with free space between them
// (kFreeWidth). Else it is the avoided obstacle's own surface, remembered from an earlier scan a few centimetres off
// (odometry drift, range noise) or seen as another cluster past a corner.
constexpr double kOwnSurfaceDistance = 0.1;

// [m] free space between two sides: no obstacle point this close to the middle of the segment joining them.
constexpr double kFreeWidth = 0.05;

// The nearest candidates tried for the other side (the ones before are the avoided obstacle's own).
constexpr std::size_t kCandidatesTried = 16;

// [m] a side's surface is located by the returns of the scan within this of its nearest one. The nearest of many
// returns lies about 2.5 σ of the range noise in front of the surface on each side: 5 cm across a passage at
// σ = 1 cm, enough to refuse a desk's gap 0.75 m wide.
constexpr double kSurfaceRadius = 0.05;

// A return is on a surface with kSupport other returns within kSupportRadius [m] (2 σ of the range noise); else it
// is an outlier, short of what its beam hit, or one of the noise's extremes.
constexpr std::size_t kSupport = 2;
constexpr double kSupportRadius = 0.02;

// The quantile of the returns' depths behind the nearest one that is the surface: their median would be on a face
// across the passage, but past a corner seen edge-on the returns recede and the median with them; the lower quartile
// is 0.7 σ in front of a face and about a quarter of kSurfaceRadius behind a wall's end seen along it.
constexpr double kSurfaceQuantile = 0.25;

struct Candidate {
  double distance = 0.0;
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  bool remembered = false;
};

// The points of `points` within `reach` of `from` and within the cone round `normal`.
void add_candidates(const Eigen::Vector2d& from, const Eigen::Vector2d& normal, double reach,
                    std::span<const Eigen::Vector2d> points, bool remembered, std::vector<Candidate>& candidates) {
  for (const Eigen::Vector2d& point : points) {
    const Eigen::Vector2d offset = point - from;
    const double distance = offset.norm();
    if (distance < reach && offset.dot(normal) >= kAcrossCosine * distance) {
      candidates.push_back({distance, point, remembered});
    }
  }
}

// Whether `robot` lies between the sides a and b: its projection on the line through them falls between them (a
// chord across a round obstacle, between a point seen now and one of its far side remembered, does not have the
// robot beside it).
bool between(const Eigen::Vector2d& robot, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d along = b - a;
  const double t = (robot - a).dot(along) / along.squaredNorm();
  return t > 0.0 && t < 1.0;
}

// Whether no point of `points` lies within kOwnSurfaceDistance of `point`.
bool apart_from(const Eigen::Vector2d& point, std::span<const Eigen::Vector2d> points) {
  return std::none_of(points.begin(), points.end(), [&](const Eigen::Vector2d& other) {
    return (other - point).squaredNorm() < kOwnSurfaceDistance * kOwnSurfaceDistance;
  });
}

// Whether no point of `points` lies within kFreeWidth of the middle three fifths of the segment a–b.
bool free_between(const Eigen::Vector2d& a, const Eigen::Vector2d& b, std::span<const Eigen::Vector2d> points) {
  const Eigen::Vector2d along = b - a;
  const double length_squared = along.squaredNorm();
  for (const Eigen::Vector2d& point : points) {
    const double t = (point - a).dot(along) / length_squared;
    if (t > 0.2 && t < 0.8 && (a + t * along - point).squaredNorm() < kFreeWidth * kFreeWidth) {
      return false;
    }
  }
  return true;
}

// Whether returns of `groups` lie within kFreeWidth of the segment from `robot` to the middle of a–b: a surface
// between the robot and that middle. Across a round obstacle seen as two groups (a few returns now, its side
// remembered from before it left the laser's view) the chord's middle is inside it, behind its near surface; between
// two obstacles the middle is free space in front of the robot.
bool middle_hidden(const Eigen::Vector2d& robot, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                   std::initializer_list<std::span<const Eigen::Vector2d>> groups) {
  const Eigen::Vector2d along = 0.5 * (a + b) - robot;
  const double length_squared = along.squaredNorm();
  if (!(length_squared > 0.0)) {
    return false;
  }
  for (const std::span<const Eigen::Vector2d> points : groups) {
    for (const Eigen::Vector2d& point : points) {
      const double t = (point - robot).dot(along) / length_squared;
      if (t > 0.0 && t < 1.0 && (robot + t * along - point).squaredNorm() < kFreeWidth * kFreeWidth) {
        return true;
      }
    }
  }
  return false;
}

// Whether `point` has kSupport other returns of `points` within kSupportRadius.
bool supported(const Eigen::Vector2d& point, std::span<const Eigen::Vector2d> points) {
  const auto near = std::count_if(points.begin(), points.end(), [&](const Eigen::Vector2d& other) {
    return (other - point).squaredNorm() <= kSupportRadius * kSupportRadius;
  });
  return static_cast<std::size_t>(near) > kSupport;  // `point` itself is among them
}

// The point of `points` nearest `robot` that is supported(), or null.
const Eigen::Vector2d* nearest_supported(const Eigen::Vector2d& robot, std::span<const Eigen::Vector2d> points) {
  std::vector<std::pair<double, const Eigen::Vector2d*>> by_distance;
  by_distance.reserve(points.size());
  for (const Eigen::Vector2d& point : points) {
    by_distance.emplace_back((point - robot).squaredNorm(), &point);
  }
  std::sort(by_distance.begin(), by_distance.end());
  for (const auto& [distance, point] : by_distance) {
    if (supported(*point, points)) {
      return point;
    }
  }
  return nullptr;
}

// [m] how far the surface of the returns of `points` round `point` lies behind it, away from the passage that
// `into_passage` (a unit vector) points into: the kSurfaceQuantile of the neighbours' depths, negative when the
// nearest return is behind most of them.
double surface_depth(const Eigen::Vector2d& point, const Eigen::Vector2d& into_passage,
                     std::span<const Eigen::Vector2d> points) {
  std::vector<double> depths;
  for (const Eigen::Vector2d& other : points) {
    if ((other - point).squaredNorm() <= kSurfaceRadius * kSurfaceRadius) {
      depths.push_back((point - other).dot(into_passage));
    }
  }
  const auto quantile = depths.begin() + static_cast<std::ptrdiff_t>(kSurfaceQuantile * (depths.size() - 1));
  std::nth_element(depths.begin(), quantile, depths.end());
  return *quantile;
}

// Whether the middle of `passage` is behind `robot` along `way_round` by more than half the passage's width.
bool come_out_of(const Eigen::Vector2d& robot, const Eigen::Vector2d& way_round, const NarrowPassage& passage) {
  return (passage.middle() - robot).dot(way_round) < -0.5 * passage.width;
}

}  // namespace

std::optional<NarrowPassage> find_narrow_passage(const Eigen::Vector2d& robot, const laser::PointGroups& clusters,
                                                 std::size_t avoided, const laser::PointGroups* remembered,
                                                 double d0, const std::optional<Eigen::Vector2d>& way_round) {
  const std::span<const Eigen::Vector2d> avoided_points = clusters[avoided];
  if (avoided_points.empty()) {
    return std::nullopt;
  }
  // The avoided obstacle's measured point nearest the robot: its boundary's B-spline may cut a corner.
  const Eigen::Vector2d* nearest = nearest_supported(robot, avoided_points);
  if (!nearest) {
    return std::nullopt;
  }
  const Eigen::Vector2d closest_point = *nearest;
  const Eigen::Vector2d from_boundary = robot - closest_point;
  const double to_boundary = from_boundary.norm();
  if (!(to_boundary > 1e-9)) {
    return std::nullopt;  // on the boundary: no normal
  }
  const Eigen::Vector2d normal = from_boundary / to_boundary;
  std::vector<Candidate> candidates;
  for (std::size_t group = 0; group < clusters.size(); ++group) {
    if (group != avoided) {
      add_candidates(closest_point, normal, 2.0 * d0, clusters[group], false, candidates);
    }
  }
  if (remembered) {
    add_candidates(closest_point, normal, 2.0 * d0, remembered->all_points(), true, candidates);
  }
  const std::span<const Eigen::Vector2d> remembered_points =
      remembered ? remembered->all_points() : std::span<const Eigen::Vector2d>();
  const std::size_t tried = std::min(candidates.size(), kCandidatesTried);
  std::partial_sort(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(tried), candidates.end(),
                    [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
  for (std::size_t i = 0; i < tried; ++i) {
    const Eigen::Vector2d& across = candidates[i].point;
    // A remembered point counts where the scan does not show a surface already (what it shows is newer). The
    // memory keeps one return per cell, too few to locate a surface by: its points are taken as they are.
    const bool other_side =
        (candidates[i].remembered || supported(across, clusters.all_points())) &&
        between(robot, closest_point, across) &&
        apart_from(across, candidates[i].remembered ? clusters.all_points() : avoided_points) &&
        free_between(closest_point, across, clusters.all_points()) &&
        free_between(closest_point, across, remembered_points) &&
        !middle_hidden(robot, closest_point, across, {clusters.all_points(), remembered_points});
    if (other_side) {
      const Eigen::Vector2d into_passage = (across - closest_point) / candidates[i].distance;
      const double avoided_depth = surface_depth(closest_point, into_passage, avoided_points);
      const double across_depth =
          candidates[i].remembered ? 0.0 : surface_depth(across, -into_passage, clusters.all_points());
      const NarrowPassage passage{closest_point - avoided_depth * into_passage, across + across_depth * into_passage,
                                  candidates[i].distance + avoided_depth + across_depth};
      if (!way_round || !come_out_of(robot, *way_round, passage)) {
        return passage;
      }
    }
  }
  return std::nullopt;
}

bool lies_ahead(const Eigen::Vector2d& robot, double way_round_angle, const NarrowPassage& passage) {
  const Eigen::Vector2d way(std::cos(way_round_angle), std::sin(way_round_angle));
  return (passage.middle() - robot).dot(way) > 0.0 && (passage.across_point - robot).dot(way) > 0.0;
}

geometry::PathError passage_middle_error(const geometry::Pose2& frame_T_robot, const NarrowPassage& passage,
                                         double way_round_angle) {
  const Eigen::Vector2d robot = frame_T_robot.translation();
  const Eigen::Vector2d from_avoided = robot - passage.avoided_point;
  const Eigen::Vector2d from_across = robot - passage.across_point;
  // f = d_A − d_B is 0 on the middle and grows along ∇f = n_A − n_B, which vanishes only on the line through the
  // sides beyond their ends (find_narrow_passage keeps the robot between them).
  const double excess = from_avoided.norm() - from_across.norm();
  const Eigen::Vector2d gradient = from_avoided.normalized() - from_across.normalized();
  if (!(gradient.norm() > 1e-9)) {
    return {0.0, geometry::angle_difference(frame_T_robot.theta, way_round_angle), 0.0};
  }
  Eigen::Vector2d tangent = Eigen::Vector2d(-gradient.y(), gradient.x()).normalized();
  if (tangent.dot(Eigen::Vector2d(std::cos(way_round_angle), std::sin(way_round_angle))) < 0.0) {
    tangent = -tangent;
  }
  const Eigen::Vector2d left(-tangent.y(), tangent.x());
  geometry::PathError error;
  error.lateral_distance = excess * gradient.dot(left) / gradient.squaredNorm();
  error.heading_error = geometry::angle_difference(frame_T_robot.theta, std::atan2(tangent.y(), tangent.x()));
  return error;
}

}  // namespace vsnav::navigation
