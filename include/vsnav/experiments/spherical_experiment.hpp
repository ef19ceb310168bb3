#pragma once

// `vsnav experiment spherical-appendix-c`, `spherical-laws`, `spherical-switching`: the reproductions of THESIS
// Appendix C and §3.6 (spherical_simulation.hpp runs them). Each case records the thesis's qualitative
// observation and whether the run reproduced it, decided from measured quantities (named in summary.json).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "vsnav/experiments/experiment.hpp"
#include "vsnav/experiments/spherical_simulation.hpp"

namespace vsnav::experiments {

/// A start of the switching experiment, named.
struct SwitchingStart {
  std::string label;             //!< "thesis-..." or "random-NNN"
  geometry::Pose2 goal_T_robot;  //!< the robot's pose in the goal frame
};

/// The thesis's planar starts (Appendix C's (0, 8, 0), (2, 2.5, 0) facing the target or turned 90° (§3.6.3.1),
/// (2, 8, 0)) followed by `random_starts` starts drawn with `seed`: 0.5–5.5 m behind the goal, ±2.5 m to the
/// side, heading within ±90°.
std::vector<SwitchingStart> switching_starts(int random_starts, std::uint64_t seed);

/// One run of the switching experiment.
struct SwitchingRecord {
  SwitchingStart start;
  SphericalRobotRun run;
};

/// The target for the switching scheme over every start: within 2 cm and 1° of the desired pose.
struct SwitchingTargets {
  double max_position_error_m = 0.0;
  double max_heading_error_deg = 0.0;
  bool all_reached = false;  //!< every run ended by the scheme's own stop ("goal reached")
  bool met() const { return all_reached && max_position_error_m <= 0.02 && max_heading_error_deg <= 1.0; }
};

SwitchingTargets switching_targets(const std::vector<SwitchingRecord>& records);

/// Appendix C: six free-camera cases in the conventional sphere frame and perspective IBVS for the x-rotation
/// (and, as the contrast the thesis names, the z-rotation) case. Writes spherical_appendix_c.csv, one PNG per case
/// (camera view on the sphere, error, velocities) and summary.json into `out_dir`.
ExperimentOutcome run_spherical_appendix_c_experiment(const std::filesystem::path& out_dir);

/// §3.6: coordinate selection (conventional vs modified frame), symmetric vs non-symmetric points (and eq. 3.37,
/// and the virtual symmetric points), the three laws on the robot, and the switching scheme from one start.
ExperimentOutcome run_spherical_laws_experiment(const std::filesystem::path& out_dir);

/// The switching scheme from switching_starts(random_starts, seed): spherical_switching.csv (final errors),
/// spherical_switching_trajectories.png, one plot per thesis start and summary.json with a record per start
/// (final_position_error_m, final_heading_error_deg) and the targets.
ExperimentOutcome run_spherical_switching_experiment(const std::filesystem::path& out_dir, int random_starts = 100,
                                                     std::uint64_t seed = 2014);

}  // namespace vsnav::experiments
