#pragma once

// `vsnav experiment servo-laws`: every servo law of vsnav::control from the fixed start set, with exact
// features and with 0.5 px feature noise; trajectories, errors and a table of final pose errors, and the
// goal-reaching law checked against the targets.

#include <filesystem>
#include <string>
#include <vector>

#include "vsnav/experiments/experiment.hpp"
#include "vsnav/experiments/servo_simulation.hpp"

namespace vsnav::experiments {

/// One row of the final-error table.
struct ServoRecord {
  std::string law;
  std::string start;
  double noise_px = 0.0;
  ServoRun run;
};

/// The targets for the goal-reaching law over every start: ≤ 2 cm and ≤ 1° with exact features,
/// ≤ 5 cm and ≤ 2° with 0.5 px noise.
struct GoalReachingTargets {
  double max_position_error_exact_m = 0.0;
  double max_heading_error_exact_deg = 0.0;
  double max_position_error_noisy_m = 0.0;
  double max_heading_error_noisy_deg = 0.0;
  bool all_reached = false;  //!< every run ended by the law's own stop ("goal reached")
  bool met() const;
};

/// Runs `laws` from every servo_law_starts() start with 0 and `noise_px` pixel noise; the noise seed of a run
/// is seed + 1000·(start index) + (law index in `laws`), so every run is reproducible on its own.
std::vector<ServoRecord> run_servo_laws(const std::vector<std::string>& laws, double noise_px, std::uint64_t seed);

GoalReachingTargets goal_reaching_targets(const std::vector<ServoRecord>& records);

/// run_servo_laws for every law, written as servo_trajectories.csv, servo_final_errors.csv,
/// servo_trajectories.png, servo_final_errors.png and summary.json into `out_dir`.
ExperimentOutcome run_servo_experiment(const std::filesystem::path& out_dir);

}  // namespace vsnav::experiments
