#include "vsnav/experiments/experiment.hpp"

#include "vsnav/error.hpp"
#include "vsnav/experiments/avoidance_experiment.hpp"
#include "vsnav/experiments/servo_experiment.hpp"
#include "vsnav/experiments/spherical_experiment.hpp"

namespace vsnav::experiments {

const std::vector<ExperimentInfo>& experiment_list() {
  static const std::vector<ExperimentInfo> list{
      {"avoidance-path-following",
       "THESIS Fig. 2.16: line following round a B-spline obstacle boundary by its envelope, direct and smooth switching"},
      {"avoidance-potential-field",
       "THESIS Fig. 2.18: line following round a circular obstacle by the potential field, direct and smooth switching"},
      {"servo-laws",
       "THESIS §6, §8: IJP, IJPU, IJC, IJCU, PBVS, 2.5-D, the three spherical IBVS laws and the goal-reaching law "
       "towards a 4-point planar target from 27 starts, exact and 0.5 px noisy features"},
      {"spherical-appendix-c",
       "THESIS Appendix C: spherical IBVS of a free camera for z/x translations and rotations, and perspective IBVS "
       "for the rotations (camera view on the sphere, errors, velocities)"},
      {"spherical-laws",
       "THESIS §3.6: coordinate selection, symmetric vs non-symmetric points (eq. 3.37, virtual symmetric points), "
       "the three spherical laws on the robot and the switching scheme"},
      {"spherical-switching",
       "THESIS §3.6.4.5: the 4-step switching scheme from the thesis's starts and 100 random ones (2 cm / 1 deg)"},
  };
  return list;
}

ExperimentOutcome run_experiment(std::string_view name, const std::filesystem::path& out_dir) {
  if (name == "avoidance-path-following") {
    return run_avoidance_experiment(AvoidanceMethod::path_following, out_dir);
  }
  if (name == "avoidance-potential-field") {
    return run_avoidance_experiment(AvoidanceMethod::potential_field, out_dir);
  }
  if (name == "servo-laws") {
    return run_servo_experiment(out_dir);
  }
  if (name == "spherical-appendix-c") {
    return run_spherical_appendix_c_experiment(out_dir);
  }
  if (name == "spherical-laws") {
    return run_spherical_laws_experiment(out_dir);
  }
  if (name == "spherical-switching") {
    return run_spherical_switching_experiment(out_dir);
  }
  std::string known;
  for (const ExperimentInfo& info : experiment_list()) {
    known += (known.empty() ? "" : ", ") + info.name;
  }
  throw InputError("unknown experiment '" + std::string(name) + "' (known: " + known +
                   "); 'vsnav experiment --list' describes them");
}

}  // namespace vsnav::experiments
