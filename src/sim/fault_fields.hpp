#pragma once

// Private to the sim module: the `faults:` section of a scenario file, read (with key paths in every error)
// and written back (scenario_to_yaml).

#include <yaml-cpp/yaml.h>

#include "vsnav/sim/faults.hpp"
#include "yaml_fields.hpp"

namespace vsnav::sim::detail {

/// Reads the `faults:` map. Throws ConfigError naming the key path (`faults.frame_drops[0].rate`).
FaultsConfig read_faults(const Field& field);

/// Writes `faults` as the value of a `faults:` key (the caller has written the key).
void write_faults(YAML::Emitter& out, const FaultsConfig& faults);

}  // namespace vsnav::sim::detail
