#include "vsnav/experiments/mission_setup.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>
#include <string_view>
#include <vector>

#include "vsnav/error.hpp"
#include "vsnav/experiments/mission.hpp"
#include "vsnav/experiments/setting_overrides.hpp"
#include "vsnav/navigation/navigation_method.hpp"
#include "vsnav/sim/indoor_scenarios.hpp"
#include "vsnav/sim/scenario_generator.hpp"

namespace vsnav::experiments {

namespace {

constexpr std::array<std::string_view, 6> kScenarioSections{"name", "world", "robot", "sensors", "mission",
                                                            "navigator"};

// `avoidance.d0=0.7` → `navigator.avoidance.d0=0.7`; scenario keys stay as they are.
std::string with_section(const std::string& setting) {
  const std::size_t end = setting.find_first_of(".[=");
  const std::string_view first = std::string_view(setting).substr(0, end);
  const bool scenario_key = std::find(kScenarioSections.begin(), kScenarioSections.end(), first) != kScenarioSections.end();
  return scenario_key || end == std::string::npos ? setting : "navigator." + setting;
}

}  // namespace

std::string method_name_list() {
  std::string list;
  for (const std::string& name : navigation::navigation_method_names()) {
    list += (list.empty() ? "" : ", ") + name;
  }
  return list;
}

void check_method_name(const std::string& method) {
  const auto& names = navigation::navigation_method_names();
  if (std::find(names.begin(), names.end(), method) == names.end()) {
    throw InputError("--method: unknown method '" + method + "' (known: " + method_name_list() + ")");
  }
}

namespace {

// The --config file over the scenario's configuration, then the method.
MissionSetup finish_setup(sim::Scenario scenario, navigation::NavigatorConfig config,
                          const std::optional<std::filesystem::path>& config_file, const std::string& method) {
  if (config_file) {
    config = navigation::load_navigator_config(*config_file, config);
  }
  MissionSetup setup;
  setup.config = navigation::with_method(config, method);
  setup.scenario = std::move(scenario);
  setup.method = method;
  return setup;
}

}  // namespace

MissionSetup mission_setup_for(sim::Scenario scenario, const std::optional<std::filesystem::path>& config_file,
                               const std::string& method) {
  check_method_name(method);
  navigation::NavigatorConfig config = navigator_config_for(scenario);
  return finish_setup(std::move(scenario), std::move(config), config_file, method);
}

namespace {

// `text` (a scenario file's contents) with `settings` applied; `source` names it in errors.
MissionSetup setup_from_text(const std::string& text, const std::filesystem::path& directory,
                             const std::string& default_name, const std::string& source,
                             std::span<const std::string> settings,
                             const std::optional<std::filesystem::path>& config_file, const std::string& method) {
  std::vector<std::string> routed;
  for (const std::string& setting : settings) {
    routed.push_back(with_section(setting));
  }
  sim::Scenario scenario;
  navigation::NavigatorConfig config;
  try {
    scenario = sim::parse_scenario(apply_setting_overrides(text, routed), directory, default_name);
    config = navigator_config_for(scenario);
  } catch (const ConfigError& e) {
    // Name the file as load_scenario does, and the --set changes when there were some.
    const std::string problem = e.problem();
    throw ConfigError(e.key_path(), problem + " (in " + source +
                                        (settings.empty() ? std::string(")") : std::string(" with the --set changes)")));
  }
  return finish_setup(std::move(scenario), std::move(config), config_file, method);
}

}  // namespace

MissionSetup load_mission_setup(const std::filesystem::path& scenario_file, std::span<const std::string> settings,
                                const std::optional<std::filesystem::path>& config_file, const std::string& method) {
  check_method_name(method);
  std::ifstream in(scenario_file);
  if (!in) {
    throw InputError("cannot open the scenario file '" + scenario_file.string() + "'");
  }
  std::stringstream text;
  text << in.rdbuf();
  const std::filesystem::path directory =
      scenario_file.has_parent_path() ? scenario_file.parent_path() : std::filesystem::path(".");
  return setup_from_text(text.str(), directory, scenario_file.stem().string(), scenario_file.string(), settings,
                         config_file, method);
}

MissionSetup batch_run_setup(const BatchRun& run, std::span<const std::string> settings) {
  if (!run.random_scenario) {
    return load_mission_setup(run.scenario_file, settings, std::nullopt, run.method);
  }
  check_method_name(run.method);
  sim::Scenario scenario = sim::generate_random_scenario(*run.random_scenario, run.random_layout);
  if (settings.empty()) {
    return mission_setup_for(std::move(scenario), std::nullopt, run.method);
  }
  // The changes apply to the file the scenario saves as (which reads back as this scenario, to the last bit).
  return setup_from_text(sim::scenario_to_yaml(scenario), ".", scenario.name,
                         (run.random_layout == "room" ? std::string("random") : run.random_layout) + " scenario " +
                             std::to_string(*run.random_scenario),
                         settings, std::nullopt,
                         run.method);
}

}  // namespace vsnav::experiments
