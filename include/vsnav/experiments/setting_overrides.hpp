#pragma once

// `--set key=value` on the command line: change one entry of a scenario file without editing it, e.g.
// `--set mission.timeout_s=20`, `--set world.obstacles[0].box.center=[3.5,0.2]`, `--set robot.max_speed=0.3`.
// Key paths are written as ConfigError names them; the value is YAML (a number, a list, a map, a word).

#include <span>
#include <string>

namespace vsnav::experiments {

/// `yaml_text` with every `key.path=value` of `settings` applied in turn: the entry is replaced, or added when
/// the last key of the path is missing from its map. Throws InputError for a setting without `=` or with an
/// empty key or value, ConfigError naming the key path when the path runs through something that is not a map
/// or list, past the end of a list, or the value is not YAML; the text is returned re-emitted as YAML
/// (comments dropped).
std::string apply_setting_overrides(const std::string& yaml_text, std::span<const std::string> settings);

}  // namespace vsnav::experiments
