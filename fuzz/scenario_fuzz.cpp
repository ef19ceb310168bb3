// The scenario loader (sim/scenario.hpp) on arbitrary YAML: a validated scenario or a ConfigError /
// InputError. An accepted scenario is also written back (scenario_to_yaml) and must load again. Image
// paths resolve in an empty folder, so only `procedural:SEED` posters and absolute paths reach a file.

#include <cstdlib>
#include <filesystem>

#include "fuzz_support.hpp"
#include "vsnav/error.hpp"
#include "vsnav/sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path base = [] {
    const auto folder = std::filesystem::temp_directory_path() / "vsnav_scenario_fuzz";
    std::filesystem::create_directories(folder);
    return folder;
  }();
  vsnav::sim::Scenario scenario;
  try {
    scenario = vsnav::sim::parse_scenario(vsnav::fuzz::as_text(data, size), base, "fuzz");
  } catch (const vsnav::ConfigError&) {
    return 0;
  } catch (const vsnav::InputError&) {
    return 0;
  }
  (void)vsnav::sim::parse_scenario(vsnav::sim::scenario_to_yaml(scenario), base, "fuzz");
  return 0;
}
