#include "vsnav/report/world_plot.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace vsnav::report {

namespace {

const Color kWall = colors::black;
const Color kObstacle = palette(1);   // orange
const Color kPoster = palette(2);     // green
const Color kStart = palette(0);      // blue
const Color kGoal = palette(3);       // red
const Color kCamera = palette(4);     // purple
const Color kScan = palette(9);       // cyan

void draw_robot(Axes& axes, const geometry::Pose2& pose, double radius, const Color& color, const std::string& label) {
  axes.circle(pose.translation(), radius, FillStyle{color.with_alpha(0.15), color, 1.0, label});
  const Eigen::Vector2d tip = pose.translation() + 1.6 * radius * Eigen::Vector2d(std::cos(pose.theta), std::sin(pose.theta));
  axes.arrow(pose.translation(), tip, LineStyle{color, 1.5, Dash::solid, ""});
}

}  // namespace

void draw_world(Axes& axes, const sim::Scenario& scenario) {
  const sim::World& world = scenario.world;
  axes.equal_aspect().xlabel("x [m]").ylabel("y [m]").title(scenario.name);
  bool first = true;
  for (const auto& polyline : world.walls) {
    axes.line(polyline, LineStyle{kWall, 2.5, Dash::solid, first ? "walls" : ""});
    first = false;
  }
  first = true;
  for (const sim::Obstacle& obstacle : world.obstacles) {
    const FillStyle style{kObstacle.with_alpha(0.35), kObstacle, 1.0, first ? "obstacles" : ""};
    if (const auto* box = std::get_if<sim::BoxObstacle>(&obstacle)) {
      const auto corners = box->footprint();
      axes.polygon(std::vector<Eigen::Vector2d>(corners.begin(), corners.end()), style);
    } else {
      const auto& cylinder = std::get<sim::CylinderObstacle>(obstacle);
      axes.circle(cylinder.center, cylinder.radius, style);
    }
    first = false;
  }
  first = true;
  for (const sim::Poster& poster : world.posters) {
    const auto corners = poster.corners();
    const std::vector<Eigen::Vector2d> edge{corners[3].head<2>(), corners[2].head<2>()};
    axes.line(edge, LineStyle{kPoster, 5.0, Dash::solid, first ? "posters" : ""});
    const Eigen::Vector2d middle = poster.center.head<2>();
    axes.arrow(middle, middle + 0.5 * poster.normal(), LineStyle{kPoster, 1.5, Dash::solid, ""});
    axes.text(middle + 0.7 * poster.normal(), poster.id, kPoster);
    first = false;
  }
  first = true;
  for (const sim::Walker& walker : world.people) {
    // Where the person stands at the start, and the way it walks.
    axes.circle(walker.path.front(), walker.radius,
                FillStyle{kPersonColor.with_alpha(0.3), kPersonColor, 1.0, first ? "people (start, path)" : ""});
    if (walker.path.size() > 1) {
      axes.line(walker.path, LineStyle{kPersonColor, 1.5, Dash::dashed, ""});
      const Eigen::Vector2d last_leg = walker.path.back() - walker.path[walker.path.size() - 2];
      const Eigen::Vector2d head_from = walker.path.back() - std::min(0.4, last_leg.norm()) * last_leg.normalized();
      axes.arrow(head_from, walker.path.back(), LineStyle{kPersonColor, 1.5, Dash::solid, ""});
    }
    first = false;
  }
  draw_robot(axes, scenario.robot.start, scenario.robot.radius, kStart, "start");
  // A route's key views before the goal, numbered in the order they are driven.
  for (std::size_t i = 0; i + 1 < scenario.mission.route.size(); ++i) {
    const geometry::Pose2& key = scenario.mission.route[i].goal;
    draw_robot(axes, key, scenario.robot.radius, kRouteColor, i == 0 ? "key views" : "");
    axes.text(key.translation() + Eigen::Vector2d(0.0, 1.4 * scenario.robot.radius), std::to_string(i + 1), kRouteColor);
  }
  draw_robot(axes, scenario.mission.goal, scenario.robot.radius, kGoal, "goal");
  axes.legend(LegendPlace::upper_left);
}

void draw_camera_view_cone(Axes& axes, const sim::Scenario& scenario, const geometry::Pose2& world_T_robot,
                           double range) {
  const sim::LevelCameraPose camera = sim::camera_pose_on_robot(world_T_robot, scenario.sensors.camera.mount);
  const double half = 0.5 * scenario.sensors.camera.hfov;
  const Eigen::Vector2d eye = camera.world_T_camera.translation();
  const double heading = camera.world_T_camera.theta;
  const auto ray = [&](double angle) {
    return Eigen::Vector2d(eye + range * Eigen::Vector2d(std::cos(heading + angle), std::sin(heading + angle)));
  };
  const std::vector<Eigen::Vector2d> wedge{eye, ray(half), ray(-half)};
  axes.polygon(wedge, FillStyle{kCamera.with_alpha(0.15), kCamera, 1.0, "camera view"});
  draw_robot(axes, world_T_robot, scenario.robot.radius, kCamera, "");
}

void draw_scan(Axes& axes, const sim::SimulatedScan& scan, const geometry::Pose2& world_T_laser) {
  std::vector<Eigen::Vector2d> points;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double range = scan.ranges[i];
    if (!std::isfinite(range)) {
      continue;
    }
    const double angle = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    points.push_back(world_T_laser * Eigen::Vector2d(range * std::cos(angle), range * std::sin(angle)));
  }
  axes.scatter(points, MarkerStyle{kScan, 1.5, Marker::circle, "laser returns"});
  axes.scatter(std::vector<Eigen::Vector2d>{world_T_laser.translation()},
               MarkerStyle{kScan, 4.0, Marker::cross, "laser"});
}

void save_world_map(const sim::Scenario& scenario, const std::filesystem::path& path,
                    const std::optional<geometry::Pose2>& camera_at) {
  Figure figure(1, 1, 900, 800);
  Axes& axes = figure.axes();
  draw_world(axes, scenario);
  if (camera_at) {
    draw_camera_view_cone(axes, scenario, *camera_at);
  }
  figure.save(path);
}

void save_scan_plot(const sim::Scenario& scenario, const sim::SimulatedScan& scan, const geometry::Pose2& world_T_robot,
                    const std::filesystem::path& path) {
  Figure figure(1, 1, 900, 800);
  Axes& axes = figure.axes();
  draw_world(axes, scenario);
  draw_robot(axes, world_T_robot, scenario.robot.radius, kScan, "");
  draw_scan(axes, scan, world_T_robot * scenario.sensors.laser.mount.robot_T_sensor());
  figure.save(path);
}

}  // namespace vsnav::report
