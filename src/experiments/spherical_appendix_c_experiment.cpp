#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "output_files.hpp"
#include "spherical_cases.hpp"
#include "vsnav/experiments/spherical_experiment.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::experiments {

ExperimentOutcome run_spherical_appendix_c_experiment(const std::filesystem::path& out_dir) {
  detail::ensure_directory(out_dir);
  spherical::Outputs out{out_dir, {}};
  std::ofstream csv = detail::open_for_writing(out.add("spherical_appendix_c.csv"));
  csv << "case,t,x,y,z,vx,vy,vz,wx,wy,wz,error_norm\n";
  std::vector<spherical::CaseReport> cases;
  const auto conventional = CameraServoModel::sphere_conventional;
  // A rotation of exactly π about the optical axis makes every azimuth error ±π, its sign a matter of rounding;
  // the z-rotation cases turn by π − 0.01 rad instead (the thesis's yaw 0 → 0.01).
  const double almost_pi_yaw = 0.01;

  cases.push_back(spherical::camera_case(
      out, csv, "pure-z-translation",
      "Fig. C.1: the features move along lines of constant longitude, the error decreases approximately "
      "exponentially and decoupled, the camera translates along z only",
      spherical::appendix_c_case(thesis_camera_pose({0.0, 8.0, 0.0}, 0.5 * geometry::pi, 0.0, geometry::pi),
                                 conventional),
      [](const CameraServoRun& run, spherical::CaseReport& c) {
        const double drift = spherical::longitude_drift(run);
        const double others = spherical::peak_of(run, {0, 1, 3, 4, 5}) / spherical::peak(run, 2);
        c.measured = {{"max_longitude_drift_rad", drift}, {"other_velocities_over_vz", others}};
        c.criterion = "longitude drift < 1e-6 rad, other velocity components < 1e-6 of vz, converged";
        c.reproduced = drift < 1e-6 && others < spherical::kAbsentShare && spherical::converged(run);
      }));
  const CameraServoCase z_rotation = spherical::appendix_c_case(
      thesis_camera_pose({0.0, 2.5, 0.0}, 0.5 * geometry::pi, 0.0, almost_pi_yaw), conventional);
  cases.push_back(spherical::camera_case(
      out, csv, "pure-z-rotation", "Fig. C.2: a pure rotation about z without the camera retreat of perspective IBVS",
      z_rotation, [](const CameraServoRun& run, spherical::CaseReport& c) {
        const double retreat = spherical::max_displacement(run);
        c.measured = {{"max_camera_displacement_m", retreat}};
        c.criterion = "the camera moves < 1 mm from its start, converged";
        c.reproduced = retreat < 1e-3 && spherical::converged(run);
      }));
  CameraServoCase z_rotation_perspective = z_rotation;
  z_rotation_perspective.model = CameraServoModel::perspective;
  cases.push_back(spherical::camera_case(
      out, csv, "pure-z-rotation-perspective",
      "§3.6.1 / Fig. C.2's contrast: perspective IBVS makes the camera retreat along its optical axis for a rotation "
      "near pi about it",
      z_rotation_perspective, [](const CameraServoRun& run, spherical::CaseReport& c) {
        const double retreat = spherical::max_displacement(run);
        c.measured = {{"max_camera_displacement_m", retreat}};
        c.criterion = "the camera moves > 0.1 m away from its start";
        c.reproduced = retreat > 0.1;
      }));
  cases.push_back(spherical::camera_case(
      out, csv, "z-translation-rotation",
      "Fig. C.3: the camera translates and rotates about z only; the feature trajectories are broken where phi "
      "crosses +-pi",
      spherical::appendix_c_case(thesis_camera_pose({0.0, 8.0, 0.0}, 0.5 * geometry::pi, 0.0, almost_pi_yaw),
                                 conventional),
      [](const CameraServoRun& run, spherical::CaseReport& c) {
        const double others = spherical::peak_of(run, {0, 1, 3, 4}) / spherical::peak_of(run, {2, 5});
        const int crossings = spherical::azimuth_cut_crossings(run);
        c.measured = {{"x_y_velocities_over_z", others}, {"azimuth_cut_crossings", crossings}};
        c.criterion = "x and y velocity components < 1e-6 of the z ones, phi crosses +-pi, converged";
        c.reproduced = others < spherical::kAbsentShare && crossings > 0 && spherical::converged(run);
      }));
  cases.push_back(spherical::camera_case(
      out, csv, "pure-x-translation",
      "Fig. C.4: the feature trajectories are approximately straight, but the camera makes an unexpected translation "
      "along z and rotation about y",
      spherical::appendix_c_case(thesis_camera_pose({2.0, 2.5, 0.0}, 0.5 * geometry::pi, 0.0, geometry::pi),
                                 conventional),
      [](const CameraServoRun& run, spherical::CaseReport& c) {
        const double vz = spherical::peak(run, 2) / spherical::peak(run, 0);
        const double wy = spherical::peak(run, 4) / spherical::peak(run, 0);
        c.measured = {
            {"vz_over_vx", vz}, {"wy_over_vx", wy}, {"feature_path_straightness", spherical::path_straightness(run)}};
        c.criterion = "peak |vz| and |wy| each > 1 % of peak |vx|";
        c.reproduced = vz > spherical::kCouplingShare && wy > spherical::kCouplingShare;
      }));
  const Eigen::Isometry3d x_rotation_start = thesis_camera_pose({0.0, 2.5, 0.0}, 0.0, 0.0, geometry::pi);
  cases.push_back(spherical::camera_case(
      out, csv, "pure-x-rotation",
      "Fig. C.5: an unexpected translation along y and z (cross-coupling in the interaction matrix), as with "
      "perspective IBVS",
      spherical::appendix_c_case(x_rotation_start, conventional),
      [](const CameraServoRun& run, spherical::CaseReport& c) {
        const double moved = spherical::max_displacement(run);
        c.measured = {{"max_camera_displacement_m", moved},
                      {"vy_over_wx", spherical::peak(run, 1) / spherical::peak(run, 3)},
                      {"vz_over_wx", spherical::peak(run, 2) / spherical::peak(run, 3)}};
        c.criterion = "the camera, which only needs to turn, moves > 1 cm";
        c.reproduced = moved > 0.01;
      }));
  cases.push_back(spherical::camera_case(
      out, csv, "x-translation-rotation", "Fig. C.7: unwanted translation and rotation about the y and z axes",
      spherical::appendix_c_case(thesis_camera_pose({2.0, 2.5, 0.0}, 0.0, 0.0, geometry::pi), conventional),
      [](const CameraServoRun& run, spherical::CaseReport& c) {
        const double wanted = spherical::peak_of(run, {0, 3});
        const double translation = spherical::peak_of(run, {1, 2}) / wanted;
        const double rotation = spherical::peak_of(run, {4, 5}) / wanted;
        c.measured = {{"vy_vz_over_wanted", translation}, {"wy_wz_over_wanted", rotation}};
        c.criterion = "peak |vy|, |vz| and peak |wy|, |wz| each > 1 % of the peak of vx, wx";
        c.reproduced = translation > spherical::kCouplingShare && rotation > spherical::kCouplingShare;
      }));
  // Fig. C.6: perspective IBVS cannot start from a 90° rotation (the points lie in the image plane); the thesis
  // uses R_x(π/9).
  cases.push_back(spherical::camera_case(
      out, csv, "perspective-x-rotation",
      "Fig. C.6: perspective IBVS for a rotation R_x(pi/9) also makes the unexpected translation",
      spherical::appendix_c_case(
          spherical::appendix_c_desired() *
              geometry::make_isometry(geometry::rotation_x(geometry::pi / 9.0), Eigen::Vector3d::Zero()),
          CameraServoModel::perspective),
      [](const CameraServoRun& run, spherical::CaseReport& c) {
        const double moved = spherical::max_displacement(run);
        c.measured = {{"max_camera_displacement_m", moved}};
        c.criterion = "the camera, which only needs to turn, moves > 1 cm";
        c.reproduced = moved > 0.01;
      }));
  nlohmann::json points = nlohmann::json::array();
  for (const Eigen::Vector3d& p : spherical::appendix_c_points()) {
    points.push_back({p.x(), p.y(), p.z()});
  }
  spherical::finish(out, "spherical-appendix-c", cases,
                    {{"points_m", points},
                     {"desired_pose", "(0, 2.5, 0), roll-pitch-yaw (pi/2, 0, pi), R = Rx Ry Rz"},
                     {"gain", CameraServoSettings{}.gain},
                     {"sample_time_s", CameraServoSettings{}.sample_time}});
  return out.outcome;
}

}  // namespace vsnav::experiments
