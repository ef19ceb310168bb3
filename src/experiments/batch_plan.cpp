#include "vsnav/experiments/batch_plan.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "vsnav/error.hpp"
#include "vsnav/navigation/navigation_method.hpp"
#include "vsnav/sim/indoor_scenarios.hpp"

namespace vsnav::experiments {

namespace {

constexpr std::uint64_t kMaxSeedCount = 1'000'000;

void expect_keys(const YAML::Node& node, const std::string& path, std::initializer_list<std::string> allowed) {
  if (!node.IsMap()) {
    throw ConfigError(path.empty() ? "(file)" : path, "expected a map");
  }
  for (const auto& item : node) {
    const std::string key = item.first.as<std::string>();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (const std::string& name : allowed) {
        list += (list.empty() ? "" : ", ") + name;
      }
      throw ConfigError(path.empty() ? key : path + "." + key, "unknown key (allowed: " + list + ")");
    }
  }
}

std::uint64_t read_seed(const YAML::Node& node, const std::string& path) {
  try {
    const long long value = node.as<long long>();
    if (value < 0) {
      throw ConfigError(path, "a seed is a whole number ≥ 0, got " + std::to_string(value));
    }
    return static_cast<std::uint64_t>(value);
  } catch (const YAML::Exception&) {
    throw ConfigError(path, "a seed is a whole number ≥ 0");
  }
}

// [a, b, c] or {first: F, count: C}.
std::vector<std::uint64_t> read_seeds(const YAML::Node& node, const std::string& path) {
  std::vector<std::uint64_t> seeds;
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      seeds.push_back(read_seed(node[i], path + "[" + std::to_string(i) + "]"));
    }
  } else if (node.IsMap()) {
    expect_keys(node, path, {"first", "count"});
    const std::uint64_t first = node["first"] ? read_seed(node["first"], path + ".first") : 0;
    if (!node["count"]) {
      throw ConfigError(path + ".count", "missing: how many seeds from `first`");
    }
    const std::uint64_t count = read_seed(node["count"], path + ".count");
    if (count > kMaxSeedCount) {
      throw ConfigError(path + ".count", "at most " + std::to_string(kMaxSeedCount) + " seeds");
    }
    for (std::uint64_t k = 0; k < count; ++k) {
      seeds.push_back(first + k);
    }
  } else {
    throw ConfigError(path, "expected a list of seeds [0, 1, 2] or {first: 0, count: 10}");
  }
  if (seeds.empty()) {
    throw ConfigError(path, "needs at least one seed");
  }
  return seeds;
}

}  // namespace

std::string BatchRun::scenario_label() const {
  if (!random_scenario) {
    return scenario_file.stem().string();
  }
  return (random_layout == "room" ? std::string("random") : random_layout) + ":" + std::to_string(*random_scenario);
}

std::string BatchRun::id() const {
  char number[32];
  std::snprintf(number, sizeof(number), "%04zu", index);
  const std::string label =
      random_scenario ? (random_layout == "room" ? std::string("random") : random_layout) + std::to_string(*random_scenario)
                      : scenario_file.stem().string();
  return std::string(number) + "_" + label + "_s" + std::to_string(seed) + "_" + method;
}

Suite load_suite(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) {
    throw InputError("cannot open the suite file '" + file.string() + "'");
  }
  std::stringstream text;
  text << in.rdbuf();
  const std::filesystem::path directory = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  try {
    YAML::Node root;
    try {
      root = YAML::Load(text.str());
    } catch (const YAML::Exception& e) {
      throw ConfigError("(file)", "not valid YAML: " + e.msg + " at line " + std::to_string(e.mark.line + 1));
    }
    expect_keys(root, "", {"scenarios", "methods"});
    Suite suite;
    const YAML::Node scenarios = root["scenarios"];
    if (!scenarios || !scenarios.IsSequence() || scenarios.size() == 0) {
      throw ConfigError("scenarios", "expected a list of {file: ..., seeds: ...} or {random: ...} entries");
    }
    for (std::size_t i = 0; i < scenarios.size(); ++i) {
      const std::string path = "scenarios[" + std::to_string(i) + "]";
      const YAML::Node entry = scenarios[i];
      expect_keys(entry, path, {"file", "seeds", "random", "layout"});
      Suite::Entry item;
      if (entry["random"]) {
        if (entry["file"] || entry["seeds"]) {
          throw ConfigError(path, "an entry is either {random: SEEDS} or {file: F, seeds: SEEDS}, not both");
        }
        item.seeds = read_seeds(entry["random"], path + ".random");
        if (const YAML::Node layout = entry["layout"]) {
          item.layout = layout.as<std::string>();
          const std::vector<std::string> known = sim::random_layout_names();
          if (std::find(known.begin(), known.end(), item.layout) == known.end()) {
            throw ConfigError(path + ".layout",
                              "must be " + sim::random_layout_list() + " (got '" + item.layout + "')");
          }
        }
      } else {
        if (entry["layout"]) {
          throw ConfigError(path + ".layout", "only a random entry has a layout");
        }
        if (!entry["file"]) {
          throw ConfigError(path + ".file", "missing: the scenario file (or use random: {first: 0, count: N})");
        }
        const std::filesystem::path scenario = entry["file"].as<std::string>();
        item.file = scenario.is_absolute() ? scenario : directory / scenario;
        if (!std::filesystem::is_regular_file(item.file)) {
          throw ConfigError(path + ".file", "no such file '" + item.file.string() + "' (paths are relative to the "
                                                                                   "suite file)");
        }
        item.seeds = entry["seeds"] ? read_seeds(entry["seeds"], path + ".seeds") : std::vector<std::uint64_t>{0};
      }
      suite.entries.push_back(std::move(item));
    }
    if (const YAML::Node methods = root["methods"]) {
      if (!methods.IsSequence() || methods.size() == 0) {
        throw ConfigError("methods", "expected a list of method names, e.g. [full, straight-line]");
      }
      for (const auto& method : methods) {
        suite.methods.push_back(method.as<std::string>());
      }
    }
    return suite;
  } catch (const ConfigError& e) {
    throw ConfigError(e.key_path(),
                      e.problem() + " (in " + file.string() + ")");
  } catch (const YAML::Exception& e) {
    throw ConfigError("(file)", "unexpected value: " + e.msg + " at line " + std::to_string(e.mark.line + 1) +
                                    " (in " + file.string() + ")");
  }
}

Suite random_suite(int count, const std::string& layout) {
  if (count < 1) {
    throw InputError("--random: the number of random scenarios must be ≥ 1, got " + std::to_string(count));
  }
  const std::vector<std::string> known = sim::random_layout_names();
  if (std::find(known.begin(), known.end(), layout) == known.end()) {
    throw InputError("--layout: must be " + sim::random_layout_list() + " (got '" + layout + "')");
  }
  Suite suite;
  Suite::Entry entry;
  entry.layout = layout;
  for (int seed = 0; seed < count; ++seed) {
    entry.seeds.push_back(static_cast<std::uint64_t>(seed));
  }
  suite.entries.push_back(std::move(entry));
  return suite;
}

std::vector<std::string> default_methods(const Suite& suite) {
  if (!suite.methods.empty()) {
    return suite.methods;
  }
  const bool routes_only = std::all_of(suite.entries.begin(), suite.entries.end(), [](const Suite::Entry& entry) {
    return entry.file.empty() && entry.layout == "route";
  });
  if (routes_only && !suite.entries.empty()) {
    return {"full", "stop-at-each-key", "no-loss-handling"};
  }
  const bool people_only = std::all_of(suite.entries.begin(), suite.entries.end(), [](const Suite::Entry& entry) {
    return entry.file.empty() && entry.layout == "people";
  });
  if (people_only && !suite.entries.empty()) {
    return {"full", "static-obstacles"};
  }
  std::vector<std::string> methods;
  for (const std::string& name : navigation::navigation_method_names()) {
    if (name != "stop-at-each-key" && name != "static-obstacles") {
      methods.push_back(name);
    }
  }
  return methods;
}

std::vector<BatchRun> plan_batch(const Suite& suite, std::span<const std::string> methods) {
  if (methods.empty()) {
    throw InputError("a batch needs at least one method");
  }
  std::set<std::string> distinct;
  for (const std::string& method : methods) {
    if (!distinct.insert(method).second) {
      throw InputError("the method '" + method + "' is given twice");
    }
  }
  std::vector<BatchRun> runs;
  std::size_t mission = 0;
  for (const Suite::Entry& entry : suite.entries) {
    for (const std::uint64_t seed : entry.seeds) {
      for (const std::string& method : methods) {
        BatchRun run;
        run.index = runs.size();
        run.mission = mission;
        run.scenario_file = entry.file;
        if (entry.file.empty()) {
          run.random_scenario = seed;
          run.random_layout = entry.layout;
        }
        run.seed = seed;
        run.method = method;
        runs.push_back(std::move(run));
      }
      ++mission;
    }
  }
  return runs;
}

Shard parse_shard(const std::string& text) {
  Shard shard;
  char slash = 0;
  std::istringstream in(text);
  if (!(in >> shard.index >> slash >> shard.count) || slash != '/' || !in.eof() || shard.count < 1 ||
      shard.index < 1 || shard.index > shard.count) {
    throw InputError("--shard: expected I/N with 1 ≤ I ≤ N (e.g. 2/4 runs the second quarter), got '" + text + "'");
  }
  return shard;
}

std::vector<BatchRun> select_shard(std::span<const BatchRun> runs, const Shard& shard) {
  std::vector<BatchRun> selected;
  for (const BatchRun& run : runs) {
    if (static_cast<int>(run.mission % static_cast<std::size_t>(shard.count)) == shard.index - 1) {
      selected.push_back(run);
    }
  }
  return selected;
}

}  // namespace vsnav::experiments
