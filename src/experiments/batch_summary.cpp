#include "vsnav/experiments/batch_summary.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "output_files.hpp"
#include "vsnav/error.hpp"
#include "vsnav/version.hpp"

namespace vsnav::experiments {

namespace {

using Json = nlohmann::ordered_json;

// The targets for `vsnav batch --random 200 --method full`.
constexpr double kTargetSuccessRate = 0.95;
constexpr double kTargetPathLengthRatio = 1.3;
constexpr double kTargetRouteFinalError = 0.03;  // [m] issue #22's median final error of a route
constexpr double kTargetRouteTimeRatio = 0.8;    // [1] issue #22: full's median time to goal over stop-at-each-key's

Json optional_number(const std::optional<double>& value) { return value ? Json(*value) : Json(nullptr); }

std::string cell(const std::optional<double>& value, const char* format) {
  if (!value) {
    return "—";
  }
  char text[32];
  std::snprintf(text, sizeof(text), format, *value);
  return text;
}

Json record_json(const BatchRecord& record) {
  const BatchRun& run = record.run;
  return {{"index", run.index},
          {"mission", run.mission},
          {"id", run.id()},
          {"scenario", run.scenario_label()},
          {"scenario_file", run.scenario_file.empty() ? Json(nullptr) : Json(run.scenario_file.string())},
          {"random_scenario", run.random_scenario ? Json(*run.random_scenario) : Json(nullptr)},
          {"random_layout", run.random_scenario ? Json(run.random_layout) : Json(nullptr)},
          {"seed", run.seed},
          {"method", run.method},
          {"crash", record.crash.empty() ? Json(nullptr) : Json(record.crash)},
          {"metrics", record.metrics ? Json::parse(report::mission_metrics_json(*record.metrics)) : Json(nullptr)}};
}

BatchRecord record_from_json(const Json& json) {
  BatchRecord record;
  record.run.index = json.at("index").get<std::size_t>();
  record.run.mission = json.at("mission").get<std::size_t>();
  if (!json.at("scenario_file").is_null()) {
    record.run.scenario_file = json.at("scenario_file").get<std::string>();
  }
  if (!json.at("random_scenario").is_null()) {
    record.run.random_scenario = json.at("random_scenario").get<std::uint64_t>();
    // Summaries written before the indoor layouts have only the room.
    if (json.contains("random_layout") && !json.at("random_layout").is_null()) {
      record.run.random_layout = json.at("random_layout").get<std::string>();
    }
  }
  record.run.seed = json.at("seed").get<std::uint64_t>();
  record.run.method = json.at("method").get<std::string>();
  if (!json.at("crash").is_null()) {
    record.crash = json.at("crash").get<std::string>();
  }
  if (!json.at("metrics").is_null()) {
    record.metrics = report::parse_mission_metrics(json.at("metrics").dump());
  }
  return record;
}

// "lost for more than 60.000000 s" → "lost for more than N s": reasons that differ only in their numbers group.
std::string without_numbers(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (std::isdigit(static_cast<unsigned char>(text[i])) != 0) {
      while (i + 1 < text.size() && (std::isdigit(static_cast<unsigned char>(text[i + 1])) != 0 || text[i + 1] == '.')) {
        ++i;
      }
      out += 'N';
    } else {
      out += text[i];
    }
  }
  return out;
}

}  // namespace

std::optional<double> median(std::vector<double> values) {
  if (values.empty()) {
    return std::nullopt;
  }
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  return values.size() % 2 == 1 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}

std::vector<MethodSummary> summarize_batch(std::span<const BatchRecord> records) {
  std::vector<const BatchRecord*> sorted;
  for (const BatchRecord& record : records) {
    sorted.push_back(&record);
  }
  std::sort(sorted.begin(), sorted.end(), [](const auto* a, const auto* b) { return a->run.index < b->run.index; });
  std::vector<std::string> order;
  std::map<std::string, std::vector<const BatchRecord*>> by_method;
  for (const BatchRecord* record : sorted) {
    if (by_method.find(record->run.method) == by_method.end()) {
      order.push_back(record->run.method);
    }
    by_method[record->run.method].push_back(record);
  }
  std::vector<MethodSummary> summaries;
  for (const std::string& method : order) {
    MethodSummary summary;
    summary.method = method;
    std::vector<double> errors, times, ratios, lost, yielding;
    int successes = 0;
    int legs = 0;
    int legs_completed = 0;
    for (const BatchRecord* record : by_method[method]) {
      ++summary.runs;
      if (!record->metrics) {
        ++summary.crashes;
        continue;
      }
      const report::MissionMetrics& m = *record->metrics;
      summary.collisions += m.collided ? 1 : 0;
      summary.stereo_fallbacks += m.stereo_fallbacks;
      summary.least_clearance_m = std::min(summary.least_clearance_m.value_or(m.min_clearance_m), m.min_clearance_m);
      summary.blind_motion_m = std::max(summary.blind_motion_m, m.blind_motion_m);
      errors.push_back(m.final_position_error_m);
      lost.push_back(m.target_lost_s);
      if (m.route) {
        RouteRunsSummary& routes = summary.routes ? *summary.routes : summary.routes.emplace();
        ++routes.runs;
        routes.stops_between_legs += m.route->stops_between_legs;
        routes.stops_at_final_goal += m.route->stops_at_final_goal;
        legs += m.route->legs;
        legs_completed += m.route->legs_completed;
      }
      if (m.people) {
        PeopleRunsSummary& people = summary.people ? *summary.people : summary.people.emplace();
        ++people.runs;
        people.collisions_robot_moving += m.people->collisions_robot_moving;
        people.collisions_while_stopped += m.people->collisions_while_stopped;
        people.least_clearance_people_m =
            std::min(people.least_clearance_people_m.value_or(m.people->min_clearance_people_m),
                     m.people->min_clearance_people_m);
        yielding.push_back(m.people->time_yielding_s);
      }
      if (m.success) {
        ++successes;
        times.push_back(m.duration_s);
        if (m.path_length_ratio) {
          ratios.push_back(*m.path_length_ratio);
        }
      }
    }
    summary.success_rate = static_cast<double>(successes) / summary.runs;
    summary.final_position_error_m = median(errors);
    summary.time_to_goal_s = median(times);
    summary.path_length_ratio = median(ratios);
    summary.target_lost_s = median(lost);
    if (summary.people) {
      summary.people->time_yielding_s = median(yielding);
    }
    if (summary.routes && legs > 0) {
      summary.routes->legs_completed = static_cast<double>(legs_completed) / legs;
    }
    summaries.push_back(summary);
  }
  return summaries;
}

BatchSummary make_batch_summary(std::string label, std::size_t batch_runs, std::vector<BatchRecord> records,
                                std::vector<std::string> settings) {
  std::sort(records.begin(), records.end(), [](const auto& a, const auto& b) { return a.run.index < b.run.index; });
  BatchSummary summary;
  summary.label = std::move(label);
  summary.batch_runs = batch_runs;
  summary.settings = std::move(settings);
  summary.methods = summarize_batch(records);
  summary.records = std::move(records);
  return summary;
}

std::string batch_summary_json(const BatchSummary& summary) {
  Json methods = Json::array();
  for (const MethodSummary& m : summary.methods) {
    methods.push_back({{"method", m.method},
                       {"runs", m.runs},
                       {"success_rate", m.success_rate},
                       {"collisions", m.collisions},
                       {"crashes", m.crashes},
                       {"final_position_error_m", optional_number(m.final_position_error_m)},
                       {"time_to_goal_s", optional_number(m.time_to_goal_s)},
                       {"path_length_ratio", optional_number(m.path_length_ratio)},
                       {"target_lost_s", optional_number(m.target_lost_s)},
                       {"stereo_fallbacks", m.stereo_fallbacks},
                       {"least_clearance_m", optional_number(m.least_clearance_m)},
                       {"blind_motion_m", m.blind_motion_m},
                       {"route_runs", m.routes ? Json(m.routes->runs) : Json(nullptr)},
                       {"stops_between_legs", m.routes ? Json(m.routes->stops_between_legs) : Json(nullptr)},
                       {"stops_at_final_goal", m.routes ? Json(m.routes->stops_at_final_goal) : Json(nullptr)},
                       {"legs_completed", m.routes ? Json(m.routes->legs_completed) : Json(nullptr)},
                       {"people_runs", m.people ? Json(m.people->runs) : Json(nullptr)},
                       {"collisions_robot_moving", m.people ? Json(m.people->collisions_robot_moving) : Json(nullptr)},
                       {"collisions_while_stopped",
                        m.people ? Json(m.people->collisions_while_stopped) : Json(nullptr)},
                       {"least_clearance_people_m",
                        m.people ? optional_number(m.people->least_clearance_people_m) : Json(nullptr)},
                       {"time_yielding_s", m.people ? optional_number(m.people->time_yielding_s) : Json(nullptr)}});
  }
  Json runs = Json::array();
  for (const BatchRecord& record : summary.records) {
    runs.push_back(record_json(record));
  }
  const Json json = {{"batch", summary.label},
                     {"version", std::string(vsnav::version)},
                     {"batch_runs", summary.batch_runs},
                     {"runs_here", summary.records.size()},
                     {"settings", summary.settings},
                     {"medians", "final_position_error_m and target_lost_s over the runs that did not crash; "
                                 "time_to_goal_s and path_length_ratio over the successful ones"},
                     {"methods", methods},
                     {"runs", runs}};
  return json.dump(2) + "\n";
}

namespace {

std::string pass_or_fail(bool pass) { return pass ? "PASS" : "FAIL"; }

// Issue #22's targets of `full` on routes: the median final error, the stops between legs, and the median time to
// goal against the naive chain's in the same batch.
void add_route_target_lines(const BatchSummary& summary, const MethodSummary& full, std::vector<std::string>& lines) {
  const bool error_ok = full.final_position_error_m && *full.final_position_error_m <= kTargetRouteFinalError;
  lines.push_back(pass_or_fail(error_ok) + " full: median final position error " +
                  cell(full.final_position_error_m, "%.4f") + " m on routes (target ≤ 0.03 m)");
  lines.push_back(pass_or_fail(full.routes->stops_between_legs == 0) + " full: " +
                  std::to_string(full.routes->stops_between_legs) + " stops between legs (target 0)");
  const auto chain = std::find_if(summary.methods.begin(), summary.methods.end(),
                                  [](const MethodSummary& m) { return m.method == "stop-at-each-key"; });
  if (chain == summary.methods.end()) {
    return;
  }
  std::optional<double> ratio;
  if (full.time_to_goal_s && chain->time_to_goal_s && *chain->time_to_goal_s > 0.0) {
    ratio = *full.time_to_goal_s / *chain->time_to_goal_s;
  }
  lines.push_back(pass_or_fail(ratio && *ratio <= kTargetRouteTimeRatio) + " full: median time to goal " +
                  cell(full.time_to_goal_s, "%.1f") + " s = " + cell(ratio, "%.2f") + " × stop-at-each-key's " +
                  cell(chain->time_to_goal_s, "%.1f") + " s (target ≤ 0.8)");
}

}  // namespace

// Issue #23's targets of `full` among people: no collision while moving, and better than static-obstacles in the
// same batch on collisions or on the median time to goal.
void add_people_target_lines(const BatchSummary& summary, const MethodSummary& full, std::vector<std::string>& lines) {
  lines.push_back(pass_or_fail(full.people->collisions_robot_moving == 0) + " full: " +
                  std::to_string(full.people->collisions_robot_moving) + " collisions while moving (target 0)");
  const auto baseline = std::find_if(summary.methods.begin(), summary.methods.end(),
                                     [](const MethodSummary& m) { return m.method == "static-obstacles"; });
  if (baseline == summary.methods.end()) {
    return;
  }
  const bool fewer_collisions = full.collisions < baseline->collisions;
  const bool faster =
      full.time_to_goal_s && baseline->time_to_goal_s && *full.time_to_goal_s < *baseline->time_to_goal_s;
  lines.push_back(pass_or_fail(fewer_collisions || faster) + " full: " + std::to_string(full.collisions) +
                  " collisions and " + cell(full.time_to_goal_s, "%.1f") + " s to the goal against static-obstacles' " +
                  std::to_string(baseline->collisions) + " and " + cell(baseline->time_to_goal_s, "%.1f") +
                  " s (target: fewer collisions or faster)");
}

std::vector<std::string> batch_target_lines(const BatchSummary& summary) {
  std::vector<std::string> lines;
  for (const MethodSummary& m : summary.methods) {
    if (m.method != "full") {
      continue;
    }
    char text[160];
    std::snprintf(text, sizeof(text), "%s full: success rate %.1f %% (target ≥ %.0f %%)",
                  m.success_rate >= kTargetSuccessRate ? "PASS" : "FAIL", 100.0 * m.success_rate,
                  100.0 * kTargetSuccessRate);
    lines.emplace_back(text);
    std::snprintf(text, sizeof(text), "%s full: %d collisions (target 0)", m.collisions == 0 ? "PASS" : "FAIL",
                  m.collisions);
    lines.emplace_back(text);
    const bool ratio_ok = m.path_length_ratio && *m.path_length_ratio <= kTargetPathLengthRatio;
    lines.push_back(std::string(ratio_ok ? "PASS" : "FAIL") + " full: median path length ratio " +
                    cell(m.path_length_ratio, "%.3f") + " (target ≤ 1.3)");
    if (m.routes) {
      add_route_target_lines(summary, m, lines);
    }
    if (m.people) {
      add_people_target_lines(summary, m, lines);
    }
  }
  return lines;
}

std::string batch_summary_markdown(const BatchSummary& summary) {
  std::ostringstream md;
  md << "# vsnav batch: " << summary.label << "\n\n";
  md << summary.records.size() << " of " << summary.batch_runs << " runs of the batch";
  if (summary.records.size() < summary.batch_runs) {
    md << " (one shard, or shards still to merge with `vsnav batch --merge`)";
  }
  md << ", vsnav " << vsnav::version << ".\n\n";
  if (!summary.settings.empty()) {
    md << "Every run with";
    for (const std::string& setting : summary.settings) {
      md << " `--set " << setting << "`";
    }
    md << ".\n\n";
  }
  md << "| method | runs | success | collisions | crashes | final position error [m] | time to goal [s] | "
        "path length ratio | target lost [s] | stereo fallbacks | least clearance [m] | blind motion [m] |\n";
  md << "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const MethodSummary& m : summary.methods) {
    char rate[32];
    std::snprintf(rate, sizeof(rate), "%.1f %%", 100.0 * m.success_rate);
    md << "| " << m.method << " | " << m.runs << " | " << rate << " | " << m.collisions << " | " << m.crashes << " | "
       << cell(m.final_position_error_m, "%.4f") << " | " << cell(m.time_to_goal_s, "%.1f") << " | "
       << cell(m.path_length_ratio, "%.3f") << " | " << cell(m.target_lost_s, "%.1f") << " | " << m.stereo_fallbacks
       << " | " << cell(m.least_clearance_m, "%.3f") << " | " << cell(std::optional<double>(m.blind_motion_m), "%.3f")
       << " |\n";
  }
  md << "\nMedians: final position error and time without the target over the runs that did not crash; time to "
        "goal and path length ratio (path length / shortest collision-free path for the robot's radius) over the "
        "successful runs. Stereo fallbacks: ticks on wheel odometry because stereo visual odometry could not "
        "measure the pair, all runs together (0 without `motion: stereo`). Least clearance: the smallest gap between the "
        "robot and a surface in any run; blind motion: the most any run drove with its leading edge where the laser "
        "had not looked.\n";
  if (std::any_of(summary.methods.begin(), summary.methods.end(), [](const MethodSummary& m) { return m.routes; })) {
    md << "\n## Routes\n\n| method | route runs | stops between legs | stops at the final goal | legs completed |\n"
          "| --- | ---: | ---: | ---: | ---: |\n";
    for (const MethodSummary& m : summary.methods) {
      if (m.routes) {
        char completed[32];
        std::snprintf(completed, sizeof(completed), "%.1f %%", 100.0 * m.routes->legs_completed);
        md << "| " << m.method << " | " << m.routes->runs << " | " << m.routes->stops_between_legs << " | "
           << m.routes->stops_at_final_goal << " | " << completed << " |\n";
      }
    }
    md << "\nStops between legs: the times a robot stood (|υ| < 0.02 m/s for more than 0.5 s) other than at the "
          "final goal, all route runs together; stops at the final goal: those that began on the last leg within "
          "1 m of its key view (the docking's manoeuvre); legs completed: the key views passed, and the goal when "
          "reached, over the key views of all route runs.\n";
  }
  if (std::any_of(summary.methods.begin(), summary.methods.end(), [](const MethodSummary& m) { return m.people; })) {
    md << "\n## People\n\n| method | runs with people | collisions while moving | collisions while stopped | "
          "least clearance to a person [m] | time yielding [s] |\n| --- | ---: | ---: | ---: | ---: | ---: |\n";
    for (const MethodSummary& m : summary.methods) {
      if (m.people) {
        md << "| " << m.method << " | " << m.people->runs << " | " << m.people->collisions_robot_moving << " | "
           << m.people->collisions_while_stopped << " | " << cell(m.people->least_clearance_people_m, "%.3f")
           << " | " << cell(m.people->time_yielding_s, "%.1f") << " |\n";
      }
    }
    md << "\nCollisions while moving: the robot went towards what it touched faster than 0.05 m/s (a wall, an "
          "obstacle or a person); while stopped: a person walked into it. Least clearance: to a person, in any run; "
          "time yielding: the median time a run slowed or stood for a moving obstacle.\n";
  }
  if (const auto targets = batch_target_lines(summary); !targets.empty()) {
    md << "\n## Targets\n\n";
    for (const std::string& line : targets) {
      md << "- " << line << "\n";
    }
  }
  // Why runs failed, per method: `timed-out`, `collided`, or the navigator's reason for giving up.
  std::map<std::pair<std::string, std::string>, int> failures;
  for (const BatchRecord& record : summary.records) {
    if (record.metrics && !record.metrics->success) {
      const std::string& reason = record.metrics->failure_reason;
      const std::string kind = reason.substr(0, reason.find(':'));
      const std::string why = kind == "failed" ? without_numbers(reason) : kind;
      ++failures[{record.run.method, why}];
    }
  }
  if (!failures.empty()) {
    md << "\n## Failures\n\n| method | runs | why |\n| --- | ---: | --- |\n";
    for (const auto& [key, count] : failures) {
      md << "| " << key.first << " | " << count << " | " << key.second << " |\n";
    }
  }
  bool first = true;
  for (const BatchRecord& record : summary.records) {
    if (record.crash.empty()) {
      continue;
    }
    if (first) {
      md << "\n## Crashed runs\n\n";
      first = false;
    }
    md << "- " << record.run.id() << ": " << record.crash << "\n";
  }
  // Every run's outcome, so that a suite of particular cases (scenarios/faults.yaml) reads case by case.
  md << "\n## Runs\n\n| run | outcome | final position error [m] | min clearance [m] | stereo fallbacks | why |\n"
        "| --- | --- | ---: | ---: | ---: | --- |\n";
  for (const BatchRecord& record : summary.records) {
    md << "| " << record.run.id() << " | ";
    if (!record.metrics) {
      md << "CRASH | — | — | — | " << record.crash << " |\n";
      continue;
    }
    const report::MissionMetrics& m = *record.metrics;
    const std::string& reason = m.failure_reason;
    const std::string outcome = m.success ? "success" : reason.substr(0, reason.find(':'));
    char numbers[64];
    std::snprintf(numbers, sizeof(numbers), "%.4f | %.3f | %d", m.final_position_error_m, m.min_clearance_m,
                  m.stereo_fallbacks);
    md << outcome << " | " << numbers << " | " << (m.success ? "" : reason) << " |\n";
  }
  md << "\nTo run one again on its own: `vsnav run FILE --seed S --method M` for a suite's scenario file; for "
        "`random:N`, `vsnav world --random N --save-scenario F` first (F is that scenario to the last bit)"
     << (summary.settings.empty() ? std::string() : std::string(", with the same `--set`s")) << ".\n";
  return md.str();
}

void write_batch_summary(const BatchSummary& summary, const std::filesystem::path& dir) {
  detail::ensure_directory(dir);
  detail::open_for_writing(dir / "summary.json") << batch_summary_json(summary);
  detail::open_for_writing(dir / "summary.md") << batch_summary_markdown(summary);
}

BatchSummary read_batch_summary(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "summary.json";
  std::ifstream in(file);
  if (!in) {
    throw InputError("cannot read '" + file.string() + "' (is '" + dir.string() + "' the --out folder of a batch?)");
  }
  try {
    const Json json = Json::parse(in);
    std::vector<BatchRecord> records;
    for (const Json& run : json.at("runs")) {
      records.push_back(record_from_json(run));
    }
    // Summaries written before `--set` came to vsnav batch have no settings.
    std::vector<std::string> settings =
        json.contains("settings") ? json.at("settings").get<std::vector<std::string>>() : std::vector<std::string>{};
    return make_batch_summary(json.at("batch").get<std::string>(), json.at("batch_runs").get<std::size_t>(),
                              std::move(records), std::move(settings));
  } catch (const Json::exception& e) {
    throw InputError("'" + file.string() + "' is not a vsnav batch summary: " + e.what());
  } catch (const InputError& e) {
    throw InputError("'" + file.string() + "': " + e.what());
  }
}

BatchSummary merge_batch_summaries(std::span<const std::filesystem::path> dirs) {
  if (dirs.empty()) {
    throw InputError("--merge: give the output folders of the shards to merge");
  }
  std::vector<BatchRecord> records;
  std::map<std::size_t, std::filesystem::path> seen;
  std::optional<BatchSummary> first;
  for (const std::filesystem::path& dir : dirs) {
    BatchSummary shard = read_batch_summary(dir);
    if (!first) {
      first = shard;
    } else if (shard.label != first->label || shard.batch_runs != first->batch_runs) {
      throw InputError("--merge: '" + dir.string() + "' holds another batch (" + shard.label + ", " +
                       std::to_string(shard.batch_runs) + " runs) than '" + dirs.front().string() + "' (" +
                       first->label + ", " + std::to_string(first->batch_runs) + " runs)");
    } else if (shard.settings != first->settings) {
      throw InputError("--merge: '" + dir.string() + "' ran with other --set changes than '" +
                       dirs.front().string() + "'; merge only the shards of one batch");
    }
    for (BatchRecord& record : shard.records) {
      const auto [where, inserted] = seen.emplace(record.run.index, dir);
      if (!inserted) {
        throw InputError("--merge: run " + record.run.id() + " is in both '" + where->second.string() + "' and '" +
                         dir.string() + "'; give each shard once");
      }
      records.push_back(std::move(record));
    }
  }
  return make_batch_summary(first->label, first->batch_runs, std::move(records), first->settings);
}

}  // namespace vsnav::experiments
