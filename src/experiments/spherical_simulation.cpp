#include "vsnav/experiments/spherical_simulation.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <memory>

#include "servo_run_steps.hpp"
#include "vsnav/control/interaction_matrix.hpp"
#include "vsnav/control/spherical_features.hpp"
#include "vsnav/control/spherical_servo.hpp"
#include "vsnav/control/symmetric_features.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::experiments {

namespace {

geometry::SphereFrame sphere_frame_of(CameraServoModel model) {
  return model == CameraServoModel::sphere_modified || model == CameraServoModel::sphere_modified_planar
             ? geometry::SphereFrame::modified
             : geometry::SphereFrame::conventional;
}

void require_positive_setting(double value, const char* name) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw InputError(std::string("camera servo simulation: ") + name + " must be > 0");
  }
}

// The points seen from `world_T_current` and from `world_T_desired` (optical frames) on the sphere.
control::SphericalServoInput observe(const std::vector<Eigen::Vector3d>& world_points,
                                     const Eigen::Isometry3d& world_T_current, const Eigen::Isometry3d& world_T_desired) {
  control::SphericalServoInput input;
  const Eigen::Isometry3d current_T_world = world_T_current.inverse();
  const Eigen::Isometry3d desired_T_world = world_T_desired.inverse();
  for (const Eigen::Vector3d& point : world_points) {
    const Eigen::Vector3d current = current_T_world * point;
    const Eigen::Vector3d desired = desired_T_world * point;
    input.current_bearings.push_back(current.normalized());
    input.current_distances.push_back(current.norm());
    input.desired_bearings.push_back(desired.normalized());
    input.desired_distances.push_back(desired.norm());
  }
  input.desired_T_current = desired_T_world * world_T_current;
  return input;
}

double rotation_angle_deg(const Eigen::Matrix3d& rotation) {
  return geometry::rad_to_deg(geometry::theta_u(rotation).norm());
}

}  // namespace

std::string camera_servo_model_name(CameraServoModel model) {
  switch (model) {
    case CameraServoModel::sphere_conventional:
      return "sphere-conventional";
    case CameraServoModel::sphere_modified:
      return "sphere-modified";
    case CameraServoModel::sphere_modified_planar:
      return "sphere-modified-planar";
    case CameraServoModel::perspective:
      return "perspective";
  }
  return "perspective";
}

Eigen::Isometry3d thesis_camera_pose(const Eigen::Vector3d& position, double roll, double pitch, double yaw) {
  return geometry::make_isometry(geometry::rotation_x(roll) * geometry::rotation_y(pitch) * geometry::rotation_z(yaw),
                                 position);
}

CameraServoRun simulate_camera_servo(const CameraServoCase& servo_case, const CameraServoSettings& settings) {
  if (servo_case.world_points.size() < 4) {
    throw InputError("camera servo simulation: needs at least 4 points (got " +
                     std::to_string(servo_case.world_points.size()) + ")");
  }
  require_positive_setting(settings.gain, "gain");
  require_positive_setting(settings.sample_time, "sample_time");
  require_positive_setting(settings.duration, "duration");
  require_positive_setting(settings.max_distance, "max_distance");
  if (!(settings.stop_error >= 0.0)) {
    throw InputError("camera servo simulation: stop_error must be >= 0");
  }
  const geometry::SphereFrame frame = sphere_frame_of(servo_case.model);
  const geometry::SphericalCamera sphere(frame);
  const Eigen::Matrix3d cam_R_model =
      servo_case.model == CameraServoModel::perspective ? Eigen::Matrix3d::Identity() : control::cam_R_sphere(frame);
  const int steps = static_cast<int>(std::ceil(settings.duration / settings.sample_time));

  CameraServoRun run;
  run.stop_reason = "time out";
  Eigen::Isometry3d world_T_cam = servo_case.world_T_start;
  for (int k = 0; k <= steps; ++k) {
    const control::SphericalServoInput seen = observe(servo_case.world_points, world_T_cam, servo_case.world_T_desired);
    CameraServoSample sample;
    sample.t = k * settings.sample_time;
    sample.world_T_cam = world_T_cam;
    Eigen::MatrixXd L;  // 2n × 6, or 2n × 3 for the planar model
    if (servo_case.model == CameraServoModel::perspective) {
      const std::size_t n = seen.current_bearings.size();
      sample.error.resize(static_cast<Eigen::Index>(2 * n));
      L.resize(static_cast<Eigen::Index>(2 * n), 6);
      bool in_front = true;
      for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d current = seen.current_distances[i] * seen.current_bearings[i];
        const Eigen::Vector3d& desired = seen.desired_bearings[i];
        sample.view.push_back(sphere.coordinates(sphere.project(current)));
        if (k == 0) {
          run.desired_view.push_back(sphere.coordinates(sphere.project(desired)));
        }
        if (current.z() < 0.01) {
          in_front = false;
          continue;
        }
        const Eigen::Vector2d x = current.head<2>() / current.z();
        const auto row = static_cast<Eigen::Index>(2 * i);
        sample.error.segment<2>(row) = x - desired.head<2>() / desired.z();
        L.middleRows<2>(row) = control::point_interaction_matrix(x, current.z());
      }
      if (!in_front) {
        run.stop_reason = "target behind the image plane";
        run.samples.push_back(sample);
        break;
      }
    } else {
      const control::SphericalServoInput servoed =
          servo_case.symmetric_virtual ? control::symmetric_virtual_input(seen) : seen;
      const control::SphericalFeatureError features = control::spherical_feature_error(servoed, frame);
      sample.error = features.error;
      sample.view = features.current;
      if (k == 0) {
        run.desired_view = features.desired;
      }
      L = features.interaction;
      if (servo_case.model == CameraServoModel::sphere_modified_planar) {
        L.resize(features.error.size(), 3);
        for (std::size_t i = 0; i < features.current.size(); ++i) {
          L.middleRows<2>(static_cast<Eigen::Index>(2 * i)) =
              control::planar_spherical_interaction_matrix(features.current[i], servoed.current_distances[i]);
        }
      }
    }
    if (sample.error.norm() < settings.stop_error) {
      run.stop_reason = "converged";
      run.samples.push_back(sample);
      break;
    }
    if ((world_T_cam.translation() - servo_case.world_T_desired.translation()).norm() > settings.max_distance) {
      run.stop_reason = "diverged";
      run.samples.push_back(sample);
      break;
    }
    if (servo_case.model == CameraServoModel::sphere_modified_planar) {
      // Eq. 3.37: only (υ_x, υ_y, ω_z).
      const Eigen::Vector3d v = -settings.gain * L.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(sample.error);
      sample.twist << v(0), v(1), 0.0, 0.0, 0.0, v(2);
    } else {
      sample.twist = -settings.gain * L.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(sample.error);
    }
    run.samples.push_back(sample);
    const Eigen::Vector3d linear = cam_R_model * sample.twist.head<3>();
    const Eigen::Vector3d angular = cam_R_model * sample.twist.tail<3>();
    world_T_cam = world_T_cam * geometry::make_isometry(geometry::rotation_from_theta_u(angular * settings.sample_time),
                                                        linear * settings.sample_time);
  }
  const Eigen::Isometry3d& final_pose = run.samples.back().world_T_cam;
  run.final_position_error_m = (final_pose.translation() - servo_case.world_T_desired.translation()).norm();
  run.final_rotation_error_deg =
      rotation_angle_deg(servo_case.world_T_desired.linear().transpose() * final_pose.linear());
  return run;
}

const std::vector<std::string>& spherical_robot_methods() {
  static const std::vector<std::string> methods{"sibvs", "sibvs-scaled-error", "sibvs-scaled-velocity", "switching"};
  return methods;
}

SphericalRobotRun simulate_spherical_robot(const std::string& method, const geometry::Pose2& start,
                                           const SphericalRobotScenario& scenario) {
  control::validate(scenario.limits, "spherical.limits");
  std::unique_ptr<control::SphericalServo> law;
  std::unique_ptr<control::SphericalSwitchingServo> switching;
  if (method == "switching") {
    switching = std::make_unique<control::SphericalSwitchingServo>(scenario.switching, scenario.robot_T_cam);
  } else if (method == "sibvs" || method == "sibvs-scaled-error" || method == "sibvs-scaled-velocity") {
    const control::SphericalServoMode mode = method == "sibvs" ? control::SphericalServoMode::constant_velocity
                                             : method == "sibvs-scaled-error"
                                                 ? control::SphericalServoMode::scaled_error
                                                 : control::SphericalServoMode::scaled_velocity;
    law = std::make_unique<control::SphericalServo>(mode, scenario.law_params, scenario.robot_T_cam);
  } else {
    std::string known;
    for (const std::string& name : spherical_robot_methods()) {
      known += (known.empty() ? "" : ", ") + name;
    }
    throw ConfigError("spherical.method", "unknown method '" + method + "' (allowed: " + known + ")");
  }
  const Eigen::Isometry3d world_T_desired = scenario.robot_T_cam;  // the goal frame is the world
  control::ErrorGrowthStop growth(scenario.growth_ticks);
  const int max_steps = static_cast<int>(std::ceil(scenario.max_duration / scenario.sample_time));
  SphericalRobotRun run;
  run.stop_reason = "time out";
  geometry::Pose2 pose = start;
  geometry::UnicycleVelocity previous{};
  for (int k = 0; k <= max_steps; ++k) {
    const Eigen::Isometry3d world_T_current = geometry::to_isometry3(pose) * scenario.robot_T_cam;
    const control::SphericalServoInput seen = observe(scenario.target_points, world_T_current, world_T_desired);
    const control::SphericalServoInput symmetric = control::symmetric_virtual_input(seen);
    const control::SphericalFeatureError features =
        control::spherical_feature_error(symmetric, geometry::SphereFrame::modified);
    SphericalRobotSample sample{k * scenario.sample_time, pose, {}, 0, features.error, features.current};
    geometry::UnicycleVelocity command;
    bool stop = false;
    if (switching) {
      const control::SwitchingOutput output = switching->compute(seen);
      sample.step = control::switching_step_number(output.step);
      command = output.command;
      if (output.at_goal) {
        run.stop_reason = "goal reached";
        stop = true;
      }
    } else {
      const control::ServoOutput output = law->compute_spherical(symmetric);
      command = output.command;
      if (growth.update(output.error_norm)) {
        run.stop_reason = "error grew";
        stop = true;
      }
    }
    if (stop) {
      run.samples.push_back(sample);
      break;
    }
    pose = detail::drive_one_period(sample, command, previous, scenario.limits, scenario.sample_time, run.samples);
  }
  detail::record_final_errors(run);
  return run;
}

}  // namespace vsnav::experiments
