#pragma once

// What `vsnav run` and `vsnav batch` need before a mission starts: the scenario, read from its file with the
// command line's `--set` changes, and the navigator's configuration — the defaults, the scenario's `navigator:`
// section, a `--config FILE` on top, then the method (`full`, `no-avoidance`, ...).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>

#include "vsnav/experiments/batch_plan.hpp"
#include "vsnav/navigation/navigator_config.hpp"
#include "vsnav/sim/scenario.hpp"

namespace vsnav::experiments {

struct MissionSetup {
  sim::Scenario scenario;
  navigation::NavigatorConfig config;
  std::string method = "full";
};

/// Reads `scenario_file` with `settings` (`KEY=VALUE`, apply_setting_overrides) applied to it first. A key whose
/// first part is not a scenario section (name, world, robot, sensors, mission, navigator) is a navigator
/// parameter: `avoidance.d0=0.7` means `navigator.avoidance.d0=0.7`. Then the configuration as above, with
/// `config_file` (when given) applied over the scenario's section. Throws ConfigError naming the key path (and
/// the file), InputError for a file that cannot be read or an unknown method (listing the known ones).
MissionSetup load_mission_setup(const std::filesystem::path& scenario_file, std::span<const std::string> settings = {},
                                const std::optional<std::filesystem::path>& config_file = std::nullopt,
                                const std::string& method = "full");

/// The same for a scenario already made (a random one).
MissionSetup mission_setup_for(sim::Scenario scenario,
                               const std::optional<std::filesystem::path>& config_file = std::nullopt,
                               const std::string& method = "full");

/// What `vsnav batch` runs for `run`, with the batch's `settings` (as load_mission_setup routes them) on every
/// run: its scenario file, or generate_scenario(run.random_scenario) — the scenario that `vsnav world --random N
/// --save-scenario F` saves, so that `vsnav run F --seed S --method M` with the same `--set`s is the same run to
/// the last bit. Errors as load_mission_setup, naming the file or `random scenario N`.
MissionSetup batch_run_setup(const BatchRun& run, std::span<const std::string> settings = {});

/// navigation::navigation_method_names() as one line: "full, no-avoidance, ...".
std::string method_name_list();

/// Throws InputError listing the methods unless `method` is one of them.
void check_method_name(const std::string& method);

}  // namespace vsnav::experiments
