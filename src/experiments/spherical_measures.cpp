#include <algorithm>
#include <cmath>

#include "spherical_cases.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::experiments::spherical {

const std::vector<Eigen::Vector3d>& appendix_c_points() {
  static const std::vector<Eigen::Vector3d> points{
      {-1.0, 0.0, -1.0}, {-1.0, 0.0, 1.0}, {1.0, 0.0, 1.0}, {1.0, 0.0, -1.0}};
  return points;
}

Eigen::Isometry3d appendix_c_desired() {
  return thesis_camera_pose({0.0, 2.5, 0.0}, 0.5 * geometry::pi, 0.0, geometry::pi);
}

CameraServoCase appendix_c_case(const Eigen::Isometry3d& start, CameraServoModel model) {
  return {appendix_c_points(), appendix_c_desired(), start, model, false};
}

double peak(const CameraServoRun& run, int component) {
  double value = 0.0;
  for (const CameraServoSample& s : run.samples) {
    value = std::max(value, std::abs(s.twist(component)));
  }
  return value;
}

double peak_of(const CameraServoRun& run, std::initializer_list<int> components) {
  double value = 0.0;
  for (const int c : components) {
    value = std::max(value, peak(run, c));
  }
  return value;
}

// Largest change of any point's azimuth from its start value [rad].
double longitude_drift(const CameraServoRun& run) {
  double drift = 0.0;
  for (const CameraServoSample& s : run.samples) {
    for (std::size_t i = 0; i < s.view.size(); ++i) {
      drift = std::max(drift, std::abs(geometry::angle_difference(s.view[i].phi, run.samples.front().view[i].phi)));
    }
  }
  return drift;
}

// Largest distance of the camera from its start [m].
double max_displacement(const CameraServoRun& run) {
  double distance = 0.0;
  for (const CameraServoSample& s : run.samples) {
    distance = std::max(distance, (s.world_T_cam.translation() - run.samples.front().world_T_cam.translation()).norm());
  }
  return distance;
}

// How often a point's azimuth jumps across ±π between two samples (the broken lines of Fig. C.3).
int azimuth_cut_crossings(const CameraServoRun& run) {
  int count = 0;
  for (std::size_t k = 1; k < run.samples.size(); ++k) {
    for (std::size_t i = 0; i < run.samples[k].view.size(); ++i) {
      count += std::abs(run.samples[k].view[i].phi - run.samples[k - 1].view[i].phi) > geometry::pi ? 1 : 0;
    }
  }
  return count;
}

// Mean over the points of (length of the path on the θ–φ plane) / (distance from its start to its end): 1 for
// straight feature trajectories. φ is unwrapped across the cut.
double path_straightness(const CameraServoRun& run) {
  double sum = 0.0;
  int counted = 0;
  for (std::size_t i = 0; i < run.samples.front().view.size(); ++i) {
    double length = 0.0;
    Eigen::Vector2d travelled = Eigen::Vector2d::Zero();
    for (std::size_t k = 1; k < run.samples.size(); ++k) {
      const Eigen::Vector2d step(
          run.samples[k].view[i].theta - run.samples[k - 1].view[i].theta,
          geometry::angle_difference(run.samples[k].view[i].phi, run.samples[k - 1].view[i].phi));
      length += step.norm();
      travelled += step;
    }
    if (travelled.norm() > 1e-6) {
      sum += length / travelled.norm();
      ++counted;
    }
  }
  return counted == 0 ? 1.0 : sum / counted;
}

double peak_linear_speed(const CameraServoRun& run) {
  double value = 0.0;
  for (const CameraServoSample& s : run.samples) {
    value = std::max(value, s.twist.head<3>().norm());
  }
  return value;
}

double peak_angular_speed(const CameraServoRun& run) {
  double value = 0.0;
  for (const CameraServoSample& s : run.samples) {
    value = std::max(value, s.twist.tail<3>().norm());
  }
  return value;
}

// How often a velocity component changes sign, counting only values above 1 % of the peak linear (angular)
// speed, so that numerical noise on an absent component does not count (a "shake": one way, then back).
int velocity_reversals(const CameraServoRun& run) {
  int count = 0;
  for (int c = 0; c < 6; ++c) {
    const double threshold = kCouplingShare * (c < 3 ? peak_linear_speed(run) : peak_angular_speed(run));
    double last_sign = 0.0;
    for (const CameraServoSample& s : run.samples) {
      if (std::abs(s.twist(c)) <= threshold) {
        continue;
      }
      const double sign = s.twist(c) > 0.0 ? 1.0 : -1.0;
      count += last_sign != 0.0 && sign != last_sign ? 1 : 0;
      last_sign = sign;
    }
  }
  return count;
}

bool converged(const CameraServoRun& run) {
  return run.final_position_error_m < 1e-3 && run.final_rotation_error_deg < 0.1;
}

}  // namespace vsnav::experiments::spherical
