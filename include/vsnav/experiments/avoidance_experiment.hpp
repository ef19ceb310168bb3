#pragma once

// `vsnav experiment avoidance-path-following` (THESIS Fig. 2.16) and `avoidance-potential-field`
// (Fig. 2.18): the reference simulation with direct and with smooth switching, written as CSV, PNG and
// summary.json, and checked against the targets.

#include <filesystem>

#include "vsnav/experiments/avoidance_simulation.hpp"
#include "vsnav/experiments/experiment.hpp"

namespace vsnav::experiments {

/// The targets for one run.
struct AvoidanceTargets {
  bool no_contact = false;       //!< clearance never below the robot radius
  bool clearance = false;        //!< min clearance ≥ d₀ − 2 cm
  bool back_on_line = false;     //!< |δ| to the line < 2 cm at the end, past the obstacle
  bool smooth_lambda = false;    //!< |Δλ| ≤ 0.05 per step (only required of smooth switching)
  bool all_required() const;     //!< every target that applies to the run's switching mode
  control::SwitchingMode mode = control::SwitchingMode::smooth;
};

AvoidanceTargets check_targets(const AvoidanceScenario& scenario, const AvoidanceSummary& summary);

/// The scenario of THESIS Fig. 2.16 (square obstacle, envelope following) or Fig. 2.18 (a circular
/// obstacle of radius 1 m, potential field) for one switching mode.
AvoidanceScenario thesis_avoidance_scenario(AvoidanceMethod method, control::SwitchingMode mode);

/// Runs both switching modes of `method` and writes avoidance_<mode>.csv, avoidance_<mode>.png and
/// summary.json into `out_dir`.
ExperimentOutcome run_avoidance_experiment(AvoidanceMethod method, const std::filesystem::path& out_dir);

}  // namespace vsnav::experiments
