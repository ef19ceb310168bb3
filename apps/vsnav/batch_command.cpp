// vsnav batch (SUITE.yaml | --random N [--layout L]) --out DIR [--jobs J] [--shard I/N] [--method NAME]... [--set KEY=VALUE]...
//             [--resume] [--run-outputs] [--quiet]
// vsnav batch --merge DIR... --out DIR
// The system benchmark (DESIGN.md): many missions, the methods compared on the same ones, summary.json and
// summary.md with one record per method, every run's metrics in DIR/runs/.

#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <optional>
#include <set>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "interruption.hpp"
#include "progress.hpp"
#include "scenario_lookup.hpp"
#include "vsnav/error.hpp"
#include "vsnav/experiments/batch_plan.hpp"
#include "vsnav/experiments/batch_runner.hpp"
#include "vsnav/experiments/batch_store.hpp"
#include "vsnav/experiments/batch_summary.hpp"
#include "vsnav/experiments/mission.hpp"
#include "vsnav/experiments/mission_recorder.hpp"
#include "vsnav/experiments/mission_setup.hpp"
#include "vsnav/navigation/navigation_method.hpp"

namespace vsnav::cli {

namespace {

struct BatchOptions {
  std::string suite;
  std::optional<int> random;
  std::string layout;
  std::string out;
  int jobs = 1;
  std::string shard;
  std::vector<std::string> methods;
  std::vector<std::string> settings;
  std::vector<std::string> merge;
  bool resume = false;
  bool run_outputs = false;
  bool quiet = false;
};

void print_table(const experiments::BatchSummary& summary) {
  std::printf("%-18s %5s %8s %10s %7s %10s %9s %7s %8s\n", "method", "runs", "success", "collisions", "crashes",
              "final [m]", "goal [s]", "ratio", "lost [s]");
  const auto cell = [](const std::optional<double>& value, const char* pattern) {
    char text[32];
    if (!value) {
      return std::string("—");
    }
    std::snprintf(text, sizeof(text), pattern, *value);
    return std::string(text);
  };
  for (const experiments::MethodSummary& m : summary.methods) {
    std::printf("%-18s %5d %7.1f%% %10d %7d %10s %9s %7s %8s\n", m.method.c_str(), m.runs, 100.0 * m.success_rate,
                m.collisions, m.crashes, cell(m.final_position_error_m, "%.4f").c_str(),
                cell(m.time_to_goal_s, "%.1f").c_str(), cell(m.path_length_ratio, "%.3f").c_str(),
                cell(m.target_lost_s, "%.1f").c_str());
  }
  for (const std::string& line : experiments::batch_target_lines(summary)) {
    std::printf("%s\n", line.c_str());
  }
}

// Copies every run's metrics (and outputs folder) of the shards into `out`/runs, so that the merged folder holds
// them all too.
void copy_runs(const std::vector<std::string>& shards, const std::filesystem::path& out) {
  const std::filesystem::path runs = out / "runs";
  std::filesystem::create_directories(runs);
  for (const std::string& shard : shards) {
    const std::filesystem::path from = std::filesystem::path(shard) / "runs";
    if (!std::filesystem::is_directory(from)) {
      continue;
    }
    for (const auto& entry : std::filesystem::directory_iterator(from)) {
      if (entry.path().extension() == ".json" || entry.is_directory()) {
        std::filesystem::copy(entry.path(), runs / entry.path().filename(),
                              std::filesystem::copy_options::overwrite_existing |
                                  std::filesystem::copy_options::recursive);
      }
    }
  }
}

int run_merge(const BatchOptions& o) {
  if (!o.suite.empty() || o.random || !o.layout.empty() || !o.shard.empty() || !o.methods.empty() ||
      !o.settings.empty()) {
    throw InputError("--merge takes only the shards' folders and --out DIR (their --set changes are in them)");
  }
  std::vector<std::filesystem::path> dirs(o.merge.begin(), o.merge.end());
  const experiments::BatchSummary summary = experiments::merge_batch_summaries(dirs);
  experiments::write_batch_summary(summary, o.out);
  copy_runs(o.merge, o.out);
  print_table(summary);
  std::cout << "vsnav batch --merge: " << summary.records.size() << " of " << summary.batch_runs << " runs from "
            << dirs.size() << " folders → " << o.out << "/summary.json, summary.md\n";
  return kExitSuccess;
}

int run_batch_command(const BatchOptions& o) {
  if (o.out.empty()) {
    throw InputError("--out DIR is required: the folder for summary.json, summary.md and runs/");
  }
  if (!o.merge.empty()) {
    return run_merge(o);
  }
  if (o.suite.empty() == !o.random.has_value()) {
    throw InputError("give either a SUITE.yaml file or --random N (run 'vsnav batch --help')");
  }
  if (!o.layout.empty() && !o.random) {
    throw InputError("--layout: only with --random N (a suite gives each random entry its own layout)");
  }
  const experiments::Suite suite = o.random ? experiments::random_suite(*o.random, o.layout.empty() ? "room" : o.layout)
                                            : experiments::load_suite(o.suite);
  std::vector<std::string> methods = o.methods;
  if (methods.empty()) {
    methods = experiments::default_methods(suite);
  }
  for (const std::string& method : methods) {
    experiments::check_method_name(method);
  }
  const std::vector<experiments::BatchRun> plan = experiments::plan_batch(suite, methods);
  const std::vector<experiments::BatchRun> runs =
      o.shard.empty() ? plan : experiments::select_shard(plan, experiments::parse_shard(o.shard));
  // Bad input stops the batch before any mission runs: every scenario file is read once here with the --set
  // changes, and the first random scenario with them.
  std::set<std::filesystem::path> files;
  bool random_checked = false;
  for (const experiments::BatchRun& run : runs) {
    if (run.random_scenario ? !std::exchange(random_checked, true) : files.insert(run.scenario_file).second) {
      experiments::batch_run_setup(run, o.settings);
    }
  }
  const std::filesystem::path out = o.out;
  experiments::BatchStore store(out);
  std::vector<experiments::BatchRecord> records;
  std::vector<experiments::BatchRun> to_run;
  if (o.resume) {
    if (std::filesystem::exists(out / "summary.json") &&
        experiments::read_batch_summary(out).settings != o.settings) {
      throw InputError("--resume: the batch in '" + out.string() +
                       "' ran with other --set changes (summary.json's \"settings\"); give the same ones");
    }
    experiments::BatchResume resume = experiments::resume_batch(runs, store);
    records = std::move(resume.done);
    to_run = std::move(resume.to_run);
  } else {
    for (const experiments::BatchRun& run : runs) {
      store.clear(run);
    }
    to_run = runs;
  }
  const std::string label =
      o.random ? "--random " + std::to_string(*o.random) + (o.layout.empty() ? "" : " --layout " + o.layout)
               : std::filesystem::path(o.suite).string();
  // One thread per mission and none inside it: the results cannot depend on --jobs.
  cv::setNumThreads(1);
  // Each run's result is on disk the moment it ends, and the summary follows: a SIGINT or SIGTERM lets the
  // running missions stop at their next tick and starts no new one; --resume goes on from there.
  const Interruption interruption;
  const auto stop_requested = [] { return Interruption::requested(); };
  const auto run_one = [&](const experiments::BatchRun& run) {
    store.start(run);  // a run that takes the process down stays marked: --resume counts it
    const experiments::MissionSetup setup = experiments::batch_run_setup(run, o.settings);
    experiments::MissionRecorder recorder(
        setup.scenario, o.run_outputs ? experiments::MissionOutputOptions{store.outputs_dir(run)}
                                      : experiments::MissionOutputOptions{});
    recorder.name_run(run.seed, run.method);
    const auto outcome = experiments::run_mission(
        setup.scenario, run.seed, setup.config,
        [&](const navigation::TickReport& tick, const sim::GroundTruth& truth, const navigation::SensorFrame& frame) {
          recorder.observe(tick, truth, frame);
        },
        stop_requested);
    return recorder.finish(outcome, run.seed, run.method);
  };
  const auto interrupted = [](const experiments::BatchRecord& record) {
    return record.metrics && record.metrics->interrupted;
  };
  Progress progress("batch", !o.quiet);
  progress.note(std::to_string(runs.size()) + " runs" +
                (o.shard.empty() ? std::string() : " (shard " + o.shard + " of " + std::to_string(plan.size()) + ")") +
                (o.resume ? ", " + std::to_string(records.size()) + " done before, " + std::to_string(to_run.size()) +
                                " to run"
                          : std::string()) +
                " on " + std::to_string(o.jobs) + " thread(s) → " + out.string() + "/");
  const std::size_t done_before = records.size();
  const auto ran = experiments::run_batch(
      to_run, o.jobs, run_one,
      [&](std::size_t done, std::size_t total, const experiments::BatchRecord& record) {
        if (interrupted(record)) {
          store.abandon(record.run);
          return;
        }
        store.save(record);
        records.push_back(record);
        experiments::write_batch_summary(experiments::make_batch_summary(label, plan.size(), records, o.settings), out);
        const std::string verdict =
            !record.metrics ? "CRASH " + record.crash : (record.metrics->success ? "success" : "failed");
        progress.count(done_before + done, done_before + total, record.run.id() + " " + verdict);
      },
      stop_requested);
  for (const experiments::BatchRun& run : to_run) {
    if (!store.finished(run)) {
      store.abandon(run);  // never started, or stopped from outside: to run on --resume, not a crash
    }
  }
  const experiments::BatchSummary summary = experiments::make_batch_summary(label, plan.size(), records, o.settings);
  experiments::write_batch_summary(summary, out);
  progress.finish();
  print_table(summary);
  std::cout << "vsnav batch: " << records.size() << " runs → " << out.string() << "/summary.json, summary.md, runs/\n";
  if (Interruption::requested()) {
    std::cout << "vsnav batch: " << Interruption::signal_name() << ": stopped with " << records.size() << " of "
              << runs.size() << " runs done; the same command with --resume runs the other "
              << runs.size() - records.size() << "\n";
    return Interruption::exit_code();
  }
  const bool crashed = std::any_of(records.begin(), records.end(), [](const auto& r) { return !r.metrics; });
  return crashed ? kExitInternal : kExitSuccess;
}

}  // namespace

void add_batch_command(CLI::App& app, Dispatch& dispatch) {
  auto options = std::make_shared<BatchOptions>();
  CLI::App* batch = app.add_subcommand(
      "batch",
      "Run many missions in parallel and compare the methods on them: summary.json and summary.md with one "
      "record per method (success rate, collisions, crashes, medians of the final error, time to goal, path "
      "length over the shortest collision-free path, time without the target), every run's metrics in runs/");
  batch->add_option("suite", options->suite,
                    "Suite file (YAML: scenarios with seeds, methods; docs/experiments.md)");
  batch->add_option("--random", options->random,
                    "Instead of a suite: N random scenarios (generate_scenario with seeds 0 … N−1)");
  batch->add_option("--layout", options->layout,
                    "With --random: room (default: obstacles in the way in one room), corridor, doorway, office "
                    "(docs/sim.md, \"Indoor scenarios\"), route (a route of key views across rooms, \"Random "
                    "routes\") or people (the room of that seed with people walking, \"People walking\")");
  batch->add_option("--out", options->out, "Output folder (required)");
  batch->add_option("--jobs", options->jobs, "Missions run in parallel (threads)")->capture_default_str();
  batch->add_option("--shard", options->shard,
                    "Run only shard I of N (I/N, 1 ≤ I ≤ N) of the batch, for spreading it over machines; merge the "
                    "shards' folders with --merge");
  batch->add_option("--method", options->methods,
                    "A method to run (repeatable; default: the suite's methods; for --layout route full, "
                    "stop-at-each-key and no-loss-handling; for --layout people full and static-obstacles; else "
                    "all but those two; known: " +
                        experiments::method_name_list() + ")")
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
  batch->add_option("--set", options->settings,
                    "Change one entry of every run's scenario, as vsnav run --set does: KEY=VALUE with KEY a key "
                    "path (mission.timeout_s=60), or a navigator parameter without its section (avoidance.d0=0.7 is "
                    "navigator.avoidance.d0). Checked before any run starts; recorded in summary.json. Repeatable")
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
  batch->add_option("--merge", options->merge, "Merge the summaries of these shard folders into --out");
  batch->add_flag("--resume", options->resume,
                  "Go on with a batch that was stopped: keep the results already in --out DIR/runs and run only the "
                  "others (a run that took the process down twice is recorded as a crash)");
  batch->add_flag("--run-outputs", options->run_outputs,
                  "Also write each run's outputs as `vsnav run` does (trajectory.csv, metrics.json, map.png/.svg, "
                  "timeseries.png, report.html) to DIR/runs/ID/");
  batch->add_flag("--quiet", options->quiet, "No progress on the console, only the summary");
  batch->footer("Each run's metrics are written to DIR/runs/ as it ends, and summary.json/summary.md after each "
                "run. SIGINT or SIGTERM stops the running missions at their next tick and starts no new one; "
                "--resume then goes on.\n"
                "Exit codes: 0 the batch ran (whatever the missions' outcomes), 2 bad suite or option, 3 a run "
                "crashed (the summary is still written and lists it), 130/143 stopped by SIGINT/SIGTERM.");
  on_selected(*batch, dispatch, options, [](const BatchOptions& o) { return run_batch_command(o); });
}

}  // namespace vsnav::cli
