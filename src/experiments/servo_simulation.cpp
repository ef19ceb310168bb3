#include "vsnav/experiments/servo_simulation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

#include "servo_run_steps.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/homography.hpp"
#include "vsnav/geometry/se3.hpp"
#include "vsnav/vision/homography_fit.hpp"

namespace vsnav::experiments {

namespace {

std::array<Eigen::Vector3d, 4> poster_corners(const ServoScenario& s) {
  // The poster faces −x, its centre on the goal camera's optical axis.
  const Eigen::Vector3d centre = s.robot_T_cam.translation() + Eigen::Vector3d(s.goal_distance, 0.0, 0.0);
  const double w = 0.5 * s.poster_width;
  const double h = 0.5 * s.poster_height;
  return {centre + Eigen::Vector3d(0.0, w, h), centre + Eigen::Vector3d(0.0, -w, h),
          centre + Eigen::Vector3d(0.0, -w, -h), centre + Eigen::Vector3d(0.0, w, -h)};
}

std::string start_label(double distance, double lateral, double heading_deg) {
  std::array<char, 64> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "d%.1f_y%+.1f_h%+.0f", distance, lateral, heading_deg);
  return buffer.data();
}

}  // namespace

std::vector<ServoStart> servo_law_starts() {
  std::vector<ServoStart> starts;
  for (const double distance : {1.5, 3.0, 5.0}) {
    for (const double lateral : {-1.5, 0.0, 1.5}) {
      for (const double heading : {-30.0, 0.0, 30.0}) {
        starts.push_back({start_label(distance, lateral, heading), {-distance, lateral, geometry::deg_to_rad(heading)}});
      }
    }
  }
  return starts;
}

std::optional<Eigen::Isometry3d> desired_T_current_from_corners(const std::vector<Eigen::Vector2d>& desired,
                                                                const std::vector<Eigen::Vector2d>& current,
                                                                double reference_plane_distance) {
  if (desired.size() != current.size()) {
    throw InputError("servo simulation: " + std::to_string(desired.size()) + " desired corners but " +
                     std::to_string(current.size()) + " current ones");
  }
  std::vector<vision::PointMatch> matches(desired.size());
  for (std::size_t i = 0; i < desired.size(); ++i) {
    matches[i] = {desired[i], current[i]};
  }
  const std::optional<Eigen::Matrix3d> current_H_desired = vision::fit_full_homography(matches);
  if (!current_H_desired) {
    return std::nullopt;  // degenerate corners: no pose this tick
  }
  std::vector<geometry::HomographyDecomposition> solutions;
  try {
    solutions = geometry::decompose_homography(*current_H_desired, desired);
  } catch (const InputError&) {
    return std::nullopt;  // a degenerate estimate (singular H): no pose this tick
  }
  if (solutions.empty()) {
    return std::nullopt;
  }
  const geometry::HomographyDecomposition best = geometry::select_decomposition(solutions);
  // X_current = R X_desired + t, t = (t/d) d.
  const Eigen::Isometry3d current_T_desired =
      geometry::make_isometry(best.R, best.t_over_d * reference_plane_distance);
  return current_T_desired.inverse();
}

ServoRun simulate_servo(const std::string& law_name, const ServoStart& start, const ServoScenario& scenario) {
  control::validate(scenario.limits, "servo.limits");
  const std::unique_ptr<control::ServoLaw> law =
      control::make_servo_law(law_name, scenario.law_params, scenario.robot_T_cam);
  const std::array<Eigen::Vector3d, 4> corners = poster_corners(scenario);
  const Eigen::Isometry3d world_T_desired = scenario.robot_T_cam;  // the goal frame is the world

  std::vector<Eigen::Vector2d> desired_points;
  for (const Eigen::Vector3d& corner : corners) {
    const Eigen::Vector3d p = world_T_desired.inverse() * corner;
    desired_points.emplace_back(p.x() / p.z(), p.y() / p.z());
  }

  std::mt19937_64 rng(scenario.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  control::ErrorGrowthStop growth(scenario.growth_ticks);
  ServoRun run;
  geometry::Pose2 pose = start.goal_T_robot;
  geometry::UnicycleVelocity previous{};
  const int max_steps = static_cast<int>(std::ceil(scenario.max_duration / scenario.sample_time));
  run.stop_reason = "time out";
  for (int k = 0; k <= max_steps; ++k) {
    const Eigen::Isometry3d world_T_current = geometry::to_isometry3(pose) * scenario.robot_T_cam;
    control::ServoInput input;
    std::vector<Eigen::Vector2d> current_points;
    bool in_front = true;
    for (const Eigen::Vector3d& corner : corners) {
      const Eigen::Vector3d p = world_T_current.inverse() * corner;
      if (p.z() < 0.05) {
        in_front = false;
        break;
      }
      run.target_visible_throughout = run.target_visible_throughout && scenario.camera.is_visible(p);
      Eigen::Vector2d pixel = scenario.camera.pixel_from_normalized({p.x() / p.z(), p.y() / p.z()});
      if (scenario.pixel_noise > 0.0) {
        const double noise_v = noise(rng);  // drawn apart: arguments are evaluated in the compiler's order
        pixel += scenario.pixel_noise * Eigen::Vector2d(noise(rng), noise_v);
      }
      current_points.push_back(scenario.camera.normalized_from_pixel(pixel));
    }
    for (std::size_t i = 0; i < current_points.size(); ++i) {
      input.points.push_back(
          {.current = current_points[i], .desired = desired_points[i], .current_depth = {}, .desired_depth = {}});
    }
    ServoSample sample{k * scenario.sample_time, pose, {}, 0.0};
    if (!in_front) {
      run.stop_reason = "target behind the camera";
      run.samples.push_back(sample);
      break;
    }
    sample.image_error = control::image_point_error(input);
    const std::optional<Eigen::Isometry3d> desired_T_current =
        desired_T_current_from_corners(desired_points, current_points, scenario.goal_distance);
    if (desired_T_current) {
      input.desired_T_current = *desired_T_current;
      const Eigen::Isometry3d current_T_desired = desired_T_current->inverse();
      for (control::ServoPoint& point : input.points) {
        // The desired depth from the poster's plane z = goal_distance of the reference view.
        const Eigen::Vector3d desired_point =
            scenario.goal_distance * Eigen::Vector3d(point.desired.x(), point.desired.y(), 1.0);
        point.desired_depth = desired_point.z();
        point.current_depth = (current_T_desired * desired_point).z();
      }
    }
    const bool depths_usable = desired_T_current.has_value() &&
                               std::all_of(input.points.begin(), input.points.end(),
                                           [](const control::ServoPoint& p) { return *p.current_depth > 0.0; });
    control::ServoOutput output;
    if (depths_usable) {
      output = law->compute(input);
    } else {
      output.command = previous;  // no pose this tick: hold the last command for one period
    }
    const double stop_error = law->stops_on_point_error() ? sample.image_error : output.error_norm;
    const bool grew = !output.at_goal && !law->has_own_stop() && growth.update(stop_error);
    if (output.at_goal || grew) {
      run.stop_reason = output.at_goal ? "goal reached" : "error grew";
      run.samples.push_back(sample);
      break;
    }
    pose = detail::drive_one_period(sample, output.command, previous, scenario.limits, scenario.sample_time, run.samples);
  }
  detail::record_final_errors(run);
  return run;
}

}  // namespace vsnav::experiments
