#include "vsnav/experiments/experiment.hpp"

#include "vsnav/error.hpp"
#include "vsnav/experiments/avoidance_experiment.hpp"
#include "vsnav/experiments/servo_experiment.hpp"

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
  std::string known;
  for (const ExperimentInfo& info : experiment_list()) {
    known += (known.empty() ? "" : ", ") + info.name;
  }
  throw InputError("unknown experiment '" + std::string(name) + "' (known: " + known +
                   "); 'vsnav experiment --list' describes them");
}

}  // namespace vsnav::experiments
