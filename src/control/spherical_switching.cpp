#include "vsnav/control/spherical_switching.hpp"

#include <algorithm>
#include <cmath>

#include "command_bounds.hpp"
#include "vsnav/control/control_parameters.hpp"
#include "vsnav/control/robot_camera_jacobian.hpp"
#include "vsnav/control/symmetric_features.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::control {

namespace {

// The robot's pose in the goal frame (x along the goal heading, y left), from the camera's pose in the desired
// camera frame, for a sphere frame with the robot's axes mounted at `mount` (forward, left) on the robot.
struct PlanarPose {
  Eigen::Vector2d position;  // [m] robot centre
  double heading = 0.0;      // [rad] uθ_z of the rotation desired → current
};

PlanarPose planar_pose(const Eigen::Isometry3d& desired_T_current, const Eigen::Vector2d& mount) {
  const Eigen::Matrix3d cam_R = cam_R_sphere(geometry::SphereFrame::modified);
  const Eigen::Matrix3d rotation = cam_R.transpose() * desired_T_current.linear() * cam_R;
  const Eigen::Vector3d camera = cam_R.transpose() * desired_T_current.translation();
  const double heading = std::atan2(rotation(1, 0), rotation(0, 0));
  const Eigen::Rotation2Dd turn(heading);
  // Robot centre = camera − R(ψ)·mount in the desired camera's axes; the goal's centre is at −mount there.
  return {camera.head<2>() - turn * mount + mount, heading};
}

double clamp_magnitude(double value, double bound) { return std::clamp(value, -bound, bound); }

}  // namespace

std::string_view switching_step_name(SwitchingStep step) {
  switch (step) {
    case SwitchingStep::face_axis:
      return "face-axis";
    case SwitchingStep::reach_axis:
      return "reach-axis";
    case SwitchingStep::align_heading:
      return "align-heading";
    case SwitchingStep::approach_goal:
      return "approach-goal";
    case SwitchingStep::done:
      return "done";
  }
  return "done";
}

int switching_step_number(SwitchingStep step) { return static_cast<int>(step) + 1; }

void validate(const SphericalSwitchingParams& params, const std::string& key_path) {
  spherical_switching_parameters().validate(params, key_path);
}

SphericalSwitchingServo::SphericalSwitchingServo(const SphericalSwitchingParams& params,
                                                 const Eigen::Isometry3d& robot_T_cam)
    : params_(params), robot_T_sphere_(robot_T_sphere(robot_T_cam, geometry::SphereFrame::modified)) {
  validate(params_);
  if ((robot_T_sphere_.linear() - Eigen::Matrix3d::Identity()).norm() > 1e-6) {
    throw ConfigError("switching.robot_T_cam",
                      "the switching scheme needs a level camera looking forward (its sphere frame with the robot's "
                      "axes)");
  }
}

SwitchingOutput SphericalSwitchingServo::compute(const SphericalServoInput& input) {
  const SymmetricVirtualTarget target = symmetric_virtual_target(input);
  const SphericalServoInput& virtual_input = target.points;
  const Eigen::Vector2d mount = robot_T_sphere_.translation().head<2>();
  const PlanarPose pose = planar_pose(input.desired_T_current, mount);
  if (!started_) {
    started_ = true;
    // Eq. 3.45 and the cone σ: the direction of the robot from the goal decides whether steps 1–2 are needed.
    const double bearing = std::atan2(pose.position.y(), pose.position.x());
    if (std::abs(bearing) > geometry::pi - params_.skip_cone) {
      step_ = SwitchingStep::align_heading;
    } else {
      step_ = SwitchingStep::face_axis;
      step1_heading_ = pose.position.y() > 0.0 ? -0.5 * geometry::pi : 0.5 * geometry::pi;
    }
  }
  const double w_max = params_.max_angular_velocity;
  const double v_max = params_.max_linear_velocity;
  // A step whose end condition holds hands over to the next in the same tick.
  while (true) {
    switch (step_) {
      case SwitchingStep::face_axis: {
        const double error = geometry::angle_difference(pose.heading, step1_heading_);
        if (std::abs(error) < params_.heading_tolerance) {
          step_ = SwitchingStep::reach_axis;
          break;
        }
        return {{0.0, clamp_magnitude(-params_.rotation_gain * error, w_max)}, step_, error, false};  // eq. 3.46
      }
      case SwitchingStep::reach_axis: {
        // The centre of the virtual points lies on the desired optical axis, `mount.y` to the left of the goal
        // axis. Driving straight (heading ≈ step1_heading_) changes only its forward coordinate G_x in the
        // sphere frame (the robot's axes); the robot centre is on the goal axis when G_x = mount.y sin ψ₁ −
        // mount.x, i.e. when the centre is seen at φ_g* = atan2(G_y, that) (eq. 3.47: ±π/2 for a camera over
        // the axle).
        const Eigen::Vector3d centre = cam_R_sphere(geometry::SphereFrame::modified).transpose() * target.current_centre;
        const double forward_goal = mount.y() * std::sin(step1_heading_) - mount.x();
        const double along_heading = centre.x() - forward_goal;
        if (std::abs(along_heading) < params_.axis_tolerance) {
          step_ = SwitchingStep::align_heading;
          break;
        }
        const double range = centre.head<2>().norm();
        const double phi_g = std::atan2(centre.y(), centre.x());
        const double phi_g_star = std::atan2(centre.y(), forward_goal);
        if (std::abs(std::sin(phi_g)) < 1e-3) {
          throw InputError("switching scheme: the goal axis is straight ahead in step 2 (the robot faces the target)");
        }
        // Eq. 3.48 for υ alone: φ̇_g = (sin φ_g / ρ_g) υ (eq. 3.49's column of υ_x at the equator).
        const double v = -params_.translation_gain * (phi_g - phi_g_star) * range / std::sin(phi_g);
        return {{clamp_magnitude(v, v_max), 0.0}, step_, along_heading, false};
      }
      case SwitchingStep::align_heading: {
        const double error = geometry::wrap_angle(pose.heading);
        if (std::abs(error) < params_.heading_tolerance) {
          step_ = SwitchingStep::approach_goal;
          break;
        }
        return {{0.0, clamp_magnitude(-params_.rotation_gain * error, w_max)}, step_, error, false};
      }
      case SwitchingStep::approach_goal: {
        const SphericalFeatureError features =
            spherical_feature_error(virtual_input, geometry::SphereFrame::modified);
        const double error_norm = features.error.norm();
        if (error_norm < params_.goal_tolerance) {
          step_ = SwitchingStep::done;
          break;
        }
        const Eigen::MatrixXd LJ = features.interaction * robot_camera_jacobian(robot_T_sphere_);
        const Eigen::VectorXd L_v = LJ.col(0);
        const Eigen::VectorXd L_w = LJ.col(1);
        // υ: eq. 3.48 on the robot's one translation; ω: eq. 3.12 with that υ.
        const double v = clamp_magnitude(-params_.translation_gain * L_v.dot(features.error) / L_v.squaredNorm(), v_max);
        const double w = -L_w.dot(params_.rotation_gain * features.error + L_v * v) / L_w.squaredNorm();
        return {detail::scale_into_bounds({v, w}, v_max, w_max), step_, error_norm, false};
      }
      case SwitchingStep::done:
        return {{0.0, 0.0}, step_, 0.0, true};
    }
  }
}

}  // namespace vsnav::control
