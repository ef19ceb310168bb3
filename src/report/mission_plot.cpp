#include "vsnav/report/mission_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "vsnav/report/world_plot.hpp"

namespace vsnav::report {

namespace {

const Color kEstimate = palette(1);  // orange: what the navigator estimates (as in camera.mp4)
// tab10 without orange (estimates) and red (the goal's colour on the map).
constexpr std::array<std::size_t, 8> kBehaviorPalette{0, 2, 4, 5, 6, 8, 9, 7};

// Behaviour names in the order they first appear.
std::vector<std::string> behavior_names(std::span<const MissionTick> ticks) {
  std::vector<std::string> names;
  for (const MissionTick& tick : ticks) {
    if (std::find(names.begin(), names.end(), tick.behavior) == names.end()) {
      names.push_back(tick.behavior);
    }
  }
  return names;
}

std::string time_label(double t) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f s", t);
  return text;
}

}  // namespace

Color behavior_color(std::span<const MissionTick> ticks, const std::string& name) {
  const std::vector<std::string> names = behavior_names(ticks);
  const auto found = std::find(names.begin(), names.end(), name);
  const auto index = static_cast<std::size_t>(found - names.begin());
  return palette(kBehaviorPalette[index % kBehaviorPalette.size()]);
}

std::string person_label(const PersonOnMap& person) {
  char text[64];
  if (person.to_s) {
    std::snprintf(text, sizeof(text), "person %.1f–%.1f s", person.from_s, *person.to_s);
  } else {
    std::snprintf(text, sizeof(text), "person from %.1f s", person.from_s);
  }
  return text;
}

void draw_mission(Axes& axes, const sim::Scenario& scenario, std::span<const MissionTick> ticks,
                  std::span<const MissionSnapshot> snapshots, std::span<const PersonOnMap> people,
                  std::span<const TrackPath> tracks) {
  draw_world(axes, scenario);
  // In red, over the world they are no part of; the legend says when they stood there.
  for (const PersonOnMap& person : people) {
    axes.circle(person.center, person.radius, FillStyle{kPersonColor.with_alpha(0.3), kPersonColor, 2.0, person_label(person)});
  }
  // Where the navigator saw something move, and its velocity at the end (the distance it covers in 1 s).
  bool first_track = true;
  for (const TrackPath& track : tracks) {
    if (track.points.empty()) {
      continue;
    }
    axes.line(track.points,
              LineStyle{kPersonColor, 1.5, Dash::dotted, first_track ? "tracked, moving (velocity × 1 s)" : ""});
    axes.arrow(track.points.back(), track.points.back() + track.last_velocity,
               LineStyle{kPersonColor, 1.5, Dash::solid, ""});
    std::string label("#");  // appended: g++ 12 warns falsely (-Wrestrict) on "literal" + std::string
    label += std::to_string(track.id);
    axes.text(track.points.back() + Eigen::Vector2d(0.05, 0.1), label, kPersonColor, 9.0);
    first_track = false;
  }
  std::vector<Eigen::Vector2d> estimate;
  for (const MissionTick& tick : ticks) {
    estimate.push_back(tick.world_T_robot_estimated.translation());
  }
  axes.line(estimate, LineStyle{colors::grey, 1.0, Dash::dashed, "estimated path"});
  // The true path in pieces of one behaviour each; a piece starts where the previous one ended.
  std::vector<std::string> labelled;
  std::size_t begin = 0;
  while (begin < ticks.size()) {
    std::size_t end = begin + 1;
    while (end < ticks.size() && ticks[end].behavior == ticks[begin].behavior) {
      ++end;
    }
    std::vector<Eigen::Vector2d> piece;
    for (std::size_t i = begin; i < std::min(end + 1, ticks.size()); ++i) {
      piece.push_back(ticks[i].world_T_robot.translation());
    }
    const std::string& name = ticks[begin].behavior;
    const bool first = std::find(labelled.begin(), labelled.end(), name) == labelled.end();
    if (first) {
      labelled.push_back(name);
    }
    axes.line(piece, LineStyle{behavior_color(ticks, name), 2.5, Dash::solid, first ? name : ""});
    begin = end;
  }
  // A route's switches: where the robot passed a key view and began the next leg.
  bool first_switch = true;
  for (std::size_t i = 1; i < ticks.size(); ++i) {
    if (ticks[i].leg != ticks[i - 1].leg) {
      axes.scatter(std::vector<Eigen::Vector2d>{ticks[i].world_T_robot.translation()},
                   MarkerStyle{kRouteColor, 6.0, Marker::triangle, first_switch ? "switch to the next key view" : ""});
      first_switch = false;
    }
  }
  bool first_boundary = true;
  bool first_goal = true;
  std::optional<Eigen::Vector2d> last_label;
  for (const MissionSnapshot& snapshot : snapshots) {
    const Eigen::Vector2d at = snapshot.world_T_robot.translation();
    axes.scatter(std::vector<Eigen::Vector2d>{at}, MarkerStyle{colors::black, 3.0, Marker::circle, ""});
    constexpr double kLabelSpacing = 0.3;  // [m] closer changes share the first one's label
    if (!last_label || (at - *last_label).norm() > kLabelSpacing) {
      axes.text(at + Eigen::Vector2d(0.05, -0.25), time_label(snapshot.t), colors::black, 9.0);
      last_label = at;
    }
    for (const auto& boundary : snapshot.boundaries) {
      axes.line(boundary, LineStyle{kEstimate, 1.5, Dash::dashed, first_boundary ? "obstacle B-spline" : ""});
      first_boundary = false;
    }
    if (snapshot.world_T_goal_estimated) {
      const geometry::Pose2& goal = *snapshot.world_T_goal_estimated;
      const Eigen::Vector2d tip = goal.translation() + 0.4 * Eigen::Vector2d(std::cos(goal.theta), std::sin(goal.theta));
      axes.scatter(std::vector<Eigen::Vector2d>{goal.translation()},
                   MarkerStyle{kEstimate, 4.0, Marker::cross, first_goal ? "estimated goal (virtual target)" : ""});
      axes.arrow(goal.translation(), tip, LineStyle{kEstimate, 1.5, Dash::solid, ""});
      first_goal = false;
    }
  }
}

void save_mission_map(const sim::Scenario& scenario, std::span<const MissionTick> ticks,
                      std::span<const MissionSnapshot> snapshots, const std::filesystem::path& path,
                      std::span<const PersonOnMap> people, std::span<const TrackPath> tracks) {
  Figure figure(1, 1, 1100, 800);
  draw_mission(figure.axes(), scenario, ticks, snapshots, people, tracks);
  figure.save(path);
}

void save_mission_timeseries(std::span<const MissionTick> ticks, const std::filesystem::path& path) {
  std::vector<double> t, v, omega, lambda, tracked_error, virtual_error, behavior;
  const std::vector<std::string> names = behavior_names(ticks);
  for (const MissionTick& tick : ticks) {
    t.push_back(tick.t);
    v.push_back(tick.v);
    omega.push_back(tick.omega);
    lambda.push_back(tick.lambda);
    tracked_error.push_back(tick.target == TargetState::tracked ? tick.visual_error_px : std::nan(""));
    virtual_error.push_back(tick.target == TargetState::estimated ? tick.visual_error_px : std::nan(""));
    behavior.push_back(static_cast<double>(std::find(names.begin(), names.end(), tick.behavior) - names.begin()));
  }
  Figure figure(5, 1, 1000, 1250);
  figure.axes(0, 0).line(t, v, LineStyle{palette(0), 1.5, Dash::solid, ""}).ylabel("υ [m/s]").title("command");
  figure.axes(1, 0).line(t, omega, LineStyle{palette(0), 1.5, Dash::solid, ""}).ylabel("ω [rad/s]");
  figure.axes(2, 0).step(t, lambda, LineStyle{palette(1), 1.5, Dash::solid, ""}).ylabel("λ").y_limits(-0.05, 1.05);
  figure.axes(3, 0)
      .line(t, tracked_error, LineStyle{palette(2), 1.5, Dash::solid, "tracked target"})
      .line(t, virtual_error, LineStyle{palette(1), 1.5, Dash::dashed, "virtual target"})
      .ylabel("visual error [px]")
      .title("RMS corner distance to the reference image")
      .legend();
  Axes& behaviors = figure.axes(4, 0);
  behaviors.step(t, behavior, LineStyle{colors::grey, 1.0, Dash::solid, ""})
      .ylabel("behaviour")
      .xlabel("t [s]")
      .y_limits(-0.5, static_cast<double>(names.size()) - 0.5);
  // Each behaviour's stretches drawn in its colour, its name where it first starts.
  for (std::size_t k = 0; k < names.size(); ++k) {
    std::vector<double> level(t.size(), std::nan(""));
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (behavior[i] == static_cast<double>(k)) {
        level[i] = behavior[i];
      }
    }
    behaviors.step(t, level, LineStyle{behavior_color(ticks, names[k]), 5.0, Dash::solid, ""});
    const auto first = std::find(behavior.begin(), behavior.end(), static_cast<double>(k)) - behavior.begin();
    behaviors.text({t[static_cast<std::size_t>(first)], static_cast<double>(k) + 0.15}, names[k], colors::black, 10.0);
  }
  figure.save(path);
}

}  // namespace vsnav::report
