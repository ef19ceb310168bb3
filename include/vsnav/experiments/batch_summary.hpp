#pragma once

// What `vsnav batch` reports: one record per method — `method`, `runs`, `success_rate`, `collisions`,
// `crashes` and the medians `final_position_error_m`, `time_to_goal_s`, `path_length_ratio`,
// `target_lost_s`, and for routes `route_runs`, `stops_between_legs`, `legs_completed` — in summary.json (with
// every run's metrics) and summary.md; and the merge of the summaries
// of a batch's shards into the summary the whole batch would have written.

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "vsnav/experiments/batch_plan.hpp"
#include "vsnav/report/mission_metrics.hpp"

namespace vsnav::experiments {

/// How one run of a batch ended.
struct BatchRecord {
  BatchRun run;
  std::optional<report::MissionMetrics> metrics;  //!< nothing when the run crashed
  std::string crash;                              //!< what went wrong, when it crashed
};

/// A method's runs of routes: how many, the times the robot stood between legs in all of them, and the share of
/// the key views they completed. At namespace scope: a nested struct with default member initializers is not
/// default-constructible inside its enclosing class for clang (`std::optional::emplace`).
struct RouteRunsSummary {
  int runs = 0;                 //!< [1] runs of a route that did not crash
  int stops_between_legs = 0;   //!< [1] over those runs together
  int stops_at_final_goal = 0;  //!< [1] over those runs together: stands docking at the last key view
  double legs_completed = 0.0;  //!< [1] legs completed / legs, over those runs together
};

/// A method's runs among people walking (metrics with the people keys): how many, their collisions while the
/// robot moved and while it stood, the least gap to a person and the median time yielding.
struct PeopleRunsSummary {
  int runs = 0;                       //!< [1] runs with people that did not crash
  int collisions_robot_moving = 0;    //!< [1] over those runs together
  int collisions_while_stopped = 0;   //!< [1]
  std::optional<double> least_clearance_people_m;  //!< [m] the smallest of the runs'
  std::optional<double> time_yielding_s;           //!< [s] median over the runs
};

/// One method over its runs. The medians are over the runs that have the quantity: final position error and
/// time without the target over every run that did not crash, time to goal and path length ratio over the
/// successful ones; nothing when no run has it.
struct MethodSummary {
  std::string method;
  int runs = 0;                      //!< [1] runs of the method, crashes included
  double success_rate = 0.0;         //!< [1] successful runs / runs
  int collisions = 0;                //!< [1] runs that touched something
  int crashes = 0;                   //!< [1] runs that ended in an internal error
  std::optional<double> final_position_error_m;  //!< [m] median
  std::optional<double> time_to_goal_s;          //!< [s] median duration of the successful runs
  std::optional<double> path_length_ratio;       //!< [1] median path length / shortest collision-free path
  std::optional<double> target_lost_s;           //!< [s] median time with the target out of sight
  /// [1] ticks, over the runs that did not crash, that fell back on wheel odometry because stereo visual
  /// odometry could not measure the pair (`stereo_fallbacks` of metrics.json; 0 with `motion: odometry`)
  int stereo_fallbacks = 0;
  std::optional<double> least_clearance_m;  //!< [m] the smallest min_clearance_m of the runs that did not crash
  double blind_motion_m = 0.0;              //!< [m] the largest blind_motion_m of a run
  /// The method's route runs (metrics with `legs`), nothing when it ran none.
  std::optional<RouteRunsSummary> routes;
  /// The method's runs among people walking (metrics with `collisions_robot_moving`), nothing when it ran none.
  std::optional<PeopleRunsSummary> people;
};

/// The median of `values` (the mean of the middle two for an even count); nothing when empty.
std::optional<double> median(std::vector<double> values);

/// One summary per method, in the order the methods first appear in `records`. The result depends only on the
/// set of records, not on their order (the order in which parallel runs finished).
std::vector<MethodSummary> summarize_batch(std::span<const BatchRecord> records);

struct BatchSummary {
  std::string label;                 //!< what was run: the suite file or `--random N`
  std::size_t batch_runs = 0;        //!< [1] runs in the whole batch, every shard together
  std::vector<std::string> settings;  //!< the batch's `--set KEY=VALUE`s, applied to every run, in order
  std::vector<MethodSummary> methods;
  std::vector<BatchRecord> records;  //!< in index order
};

/// The summary of `records` (sorted by index here), made with `settings`.
BatchSummary make_batch_summary(std::string label, std::size_t batch_runs, std::vector<BatchRecord> records,
                                std::vector<std::string> settings = {});

/// summary.json's text.
std::string batch_summary_json(const BatchSummary& summary);
/// summary.md's text: the table of methods, the targets of the `full` method, the crashed runs.
std::string batch_summary_markdown(const BatchSummary& summary);
/// Lines saying whether the `full` method meets the targets (≥ 95 % success, no collision, median path
/// length ratio ≤ 1.3; for routes also a median final error ≤ 3 cm, no stop between legs and, when
/// `stop-at-each-key` ran too, a median time to goal ≤ 0.8 × its), each starting PASS or FAIL; empty when `full`
/// was not run.
std::vector<std::string> batch_target_lines(const BatchSummary& summary);

/// Writes `dir`/summary.json and `dir`/summary.md; throws InputError when they cannot be written.
void write_batch_summary(const BatchSummary& summary, const std::filesystem::path& dir);
/// Reads `dir`/summary.json; throws InputError naming the file when it is missing or not a batch summary.
BatchSummary read_batch_summary(const std::filesystem::path& dir);

/// The summaries of the shards in `dirs` as one: their records together, the methods summarised again.
/// Throws InputError when a run appears in two of them, when they come from different batches (labels, sizes
/// or `--set`s differ), or when `dirs` is empty.
BatchSummary merge_batch_summaries(std::span<const std::filesystem::path> dirs);

}  // namespace vsnav::experiments
