#pragma once

// Private to the experiments module: what the three spherical experiments (THESIS §3.6, Appendix C) share — the
// measures taken on a camera's run, the report of one case (plot, CSV row, verdict) and the summary.

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "vsnav/experiments/spherical_experiment.hpp"

namespace vsnav::experiments::spherical {

// A velocity component counts as "motion" when its peak exceeds this share of the wanted components' peak: far
// above the 1e-12 of the numerical noise of a motion that is absent by symmetry, far below a visible coupling.
inline constexpr double kCouplingShare = 0.01;
// Numerically absent: a component whose peak is below this share of the wanted peak.
inline constexpr double kAbsentShare = 1e-6;

// Appendix C's points and desired view: the camera 2.5 m from the square's centre, looking at it along −y.
const std::vector<Eigen::Vector3d>& appendix_c_points();
Eigen::Isometry3d appendix_c_desired();
CameraServoCase appendix_c_case(const Eigen::Isometry3d& start, CameraServoModel model);

// --- measures of a camera's run (spherical_measures.cpp) ----------------------------------------------------------

double peak(const CameraServoRun& run, int component);
double peak_of(const CameraServoRun& run, std::initializer_list<int> components);
// Largest change of any point's azimuth from its start value [rad].
double longitude_drift(const CameraServoRun& run);
double max_displacement(const CameraServoRun& run);
int azimuth_cut_crossings(const CameraServoRun& run);
double path_straightness(const CameraServoRun& run);
double peak_linear_speed(const CameraServoRun& run);
double peak_angular_speed(const CameraServoRun& run);
int velocity_reversals(const CameraServoRun& run);
bool converged(const CameraServoRun& run);

// --- reports (spherical_case_report.cpp) --------------------------------------------------------------------------

// One case of a summary: the thesis's observation, what was measured and whether that reproduces it.
struct CaseReport {
  std::string name;
  std::string observation;
  nlohmann::json measured;
  std::string criterion;  // how `reproduced` follows from `measured`
  bool reproduced = false;
  std::string plot;
};

// The output folder of one experiment and the outcome it reports.
struct Outputs {
  std::filesystem::path dir;
  ExperimentOutcome outcome;
  std::filesystem::path add(const std::string& file) {
    outcome.files.push_back(dir / file);
    return dir / file;
  }
};

std::string verdict_line(const CaseReport& c);
std::string format(double value);
void plot_robot_run(const std::filesystem::path& path, const std::string& title, const SphericalRobotRun& run,
                    const SphericalRobotScenario& scenario);
// A free-camera case run, plotted, written to the CSV and judged by `judge` (which fills measured, criterion
// and reproduced).
CaseReport camera_case(Outputs& out, std::ofstream& csv, const std::string& name, const std::string& observation,
                       const CameraServoCase& servo_case,
                       const std::function<void(const CameraServoRun&, CaseReport&)>& judge,
                       const CameraServoSettings& settings = {});
// summary.json: every case, all_reproduced, and targets_met (all reproduced unless `extra` says otherwise).
void finish(Outputs& out, const std::string& experiment, const std::vector<CaseReport>& cases,
            nlohmann::json extra = nlohmann::json::object());

}  // namespace vsnav::experiments::spherical
