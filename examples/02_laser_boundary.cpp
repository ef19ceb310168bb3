// Example 2: from a laser scan to the obstacle boundary the avoidance law follows.
//
// A URG-04LX-like laser (682 beams over 240°, 5 m) on the robot's nose sees a round post of 0.25 m radius
// 1.5 m ahead and slightly to the left. The pipeline of THESIS §4 turns the scan into one obstacle with a
// convex chain and a B-spline boundary; collision prediction says when driving straight at 0.2 m/s would
// touch it; the errors (δ, α, χ) on the envelope ξ₀ are what the path-following law of §5 takes.

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <vsnav/geometry/angle.hpp>
#include <vsnav/laser/collision_prediction.hpp>
#include <vsnav/laser/obstacle_boundary.hpp>
#include <vsnav/laser/obstacle_model.hpp>

int main() {
  namespace geo = vsnav::geometry;
  namespace laser = vsnav::laser;

  // The scan, in the laser frame: ray casting against the circle |p − c| = r.
  const Eigen::Vector2d post(1.5, 0.1);
  const double post_radius = 0.25;
  laser::LaserScan scan;
  scan.angle_min = -geo::deg_to_rad(120.0);
  scan.angle_increment = geo::deg_to_rad(240.0) / 681.0;
  scan.range_min = 0.02;
  scan.range_max = 5.0;
  for (int i = 0; i < 682; ++i) {
    const double angle = scan.beam_angle(static_cast<std::size_t>(i));
    const Eigen::Vector2d ray(std::cos(angle), std::sin(angle));
    const double along = ray.dot(post);
    const double discriminant = along * along - post.squaredNorm() + post_radius * post_radius;
    scan.ranges.push_back(discriminant >= 0.0 ? along - std::sqrt(discriminant) : scan.range_max);  // max: no echo
  }

  // The laser sits 0.2 m ahead of the robot's origin: everything comes out in the robot frame.
  const geo::Pose2 robot_T_laser{0.2, 0.0, 0.0};
  laser::ObstacleModel model({}, robot_T_laser);
  const std::size_t obstacles = model.update(scan);
  std::cout << obstacles << " obstacle(s); obstacle 0: " << model.points(0).size() << " points, convex chain of "
            << model.convex_chain(0).size() << " vertices, boundary " << std::setprecision(3)
            << model.boundary(0).length() << " m long\n";

  // Driving straight at 0.2 m/s with a 0.25 m disk footprint: when would the robot touch the post? The
  // default horizon (4 s, 0.8 m) is too short for a post 1.2 m away; look 10 s ahead.
  const laser::ControlFunction straight = [](const geo::Pose2&, double) { return geo::UnicycleVelocity{0.2, 0.0}; };
  laser::CollisionPredictionParams prediction;
  prediction.horizon = 10.0;
  const auto contact =
      laser::predict_collision({}, straight, laser::Footprint::disk(0.25), model.clusters(), prediction);
  if (!contact) {
    std::cerr << "expected a predicted collision\n";
    return EXIT_FAILURE;
  }
  std::cout << "collision predicted after " << contact->time << " s with obstacle " << contact->obstacle << "\n";

  // Going round it counter-clockwise (keeping it on the left): the errors on ξ₀ at d₀ = 0.45 m.
  const auto errors = laser::obstacle_boundary_errors(model.boundary(0), {}, laser::Circumnavigation::counter_clockwise);
  std::cout << "distance to the boundary " << errors.distance << " m; on xi_0: delta = "
            << errors.inner_envelope.lateral_distance << " m, alpha = " << errors.inner_envelope.heading_error
            << " rad, chi = " << errors.inner_envelope.curvature << " 1/m\n";

  // The post's surface is 1.5 − 0.25 ≈ 1.25 m from the robot; the spline through the chain is within thr_p.
  const double expected_distance = (post + robot_T_laser.translation()).norm() - post_radius;
  const bool ok = obstacles == 1 && std::abs(errors.distance - expected_distance) < 0.05 &&
                  errors.inner_envelope.lateral_distance < 0.0;  // right of a counter-clockwise path
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
