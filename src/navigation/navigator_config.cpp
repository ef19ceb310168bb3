#include "vsnav/navigation/navigator_config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

#include "vsnav/error.hpp"
#include "vsnav/navigation/navigation_parameters.hpp"

namespace vsnav::navigation {

namespace {

constexpr std::string_view kRoot = "navigator";

std::string full_key(std::string_view key) { return std::string(kRoot) + "." + std::string(key); }

// Nested maps → dotted keys; scalars and the lists of list_keys() set, anything else refused.
void apply_node(NavigatorConfig& config, const YAML::Node& node, const std::string& key) {
  if (node.IsMap()) {
    for (const auto& entry : node) {
      std::string name;
      try {
        name = entry.first.as<std::string>();
      } catch (const YAML::Exception&) {
        throw ConfigError(key.empty() ? std::string(kRoot) : full_key(key), "keys must be names");
      }
      apply_node(config, entry.second, key.empty() ? name : key + "." + name);
    }
    return;
  }
  if (key.empty()) {
    if (node.IsNull()) {
      return;
    }
    throw ConfigError(std::string(kRoot), "expected a map of parameters (e.g. avoidance: {d0: 0.6})");
  }
  const auto* binding = navigator_parameters().find(key);
  if (node.IsSequence() && binding && binding->list) {
    std::string joined;
    for (const auto& item : node) {
      if (!item.IsScalar()) {
        throw ConfigError(full_key(key), "expected a list of numbers, e.g. [1.0, 0.8]");
      }
      joined += (joined.empty() ? "" : ", ") + item.Scalar();
    }
    set_parameter(config, key, joined);
    return;
  }
  if (!node.IsScalar()) {
    throw ConfigError(full_key(key), "expected a single value, not a list or a map");
  }
  set_parameter(config, key, node.Scalar());
}

}  // namespace

DeactivationRule deactivation_rule_from_name(std::string_view name, const std::string& key_path) {
  if (name == "escape") {
    return DeactivationRule::escape;
  }
  if (name == "straight-line") {
    return DeactivationRule::straight_line;
  }
  throw ConfigError(key_path, "must be escape or straight-line (got '" + std::string(name) + "')");
}

std::string_view to_string(DeactivationRule rule) {
  return rule == DeactivationRule::escape ? "escape" : "straight-line";
}

AvoidanceMethod avoidance_method_from_name(std::string_view name, const std::string& key_path) {
  if (name == "path-following") {
    return AvoidanceMethod::path_following;
  }
  if (name == "potential-field") {
    return AvoidanceMethod::potential_field;
  }
  throw ConfigError(key_path, "must be path-following or potential-field (got '" + std::string(name) + "')");
}

std::string_view to_string(AvoidanceMethod method) {
  return method == AvoidanceMethod::path_following ? "path-following" : "potential-field";
}

void validate(const NavigatorConfig& config) { navigator_parameters().validate(config, kRoot); }

void set_parameter(NavigatorConfig& config, std::string_view key, std::string_view value) {
  if (key.starts_with("navigator.")) {
    key.remove_prefix(kRoot.size() + 1);
  }
  navigator_parameters().set(config, key, value, kRoot);
}

std::vector<std::string> navigator_parameter_keys() {
  std::vector<std::string> keys = navigator_parameters().keys();
  std::sort(keys.begin(), keys.end());
  return keys;
}

NavigatorConfig parse_navigator_config(std::string_view yaml_text, const NavigatorConfig& base) {
  NavigatorConfig config = base;
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::Exception& e) {
    throw ConfigError(std::string(kRoot), "not valid YAML: " + e.msg + " at line " + std::to_string(e.mark.line + 1));
  }
  apply_node(config, root, "");
  validate(config);
  return config;
}

NavigatorConfig load_navigator_config(const std::filesystem::path& file, const NavigatorConfig& base) {
  std::ifstream in(file);
  if (!in) {
    throw InputError("cannot open the navigator configuration file '" + file.string() + "'");
  }
  std::stringstream text;
  text << in.rdbuf();
  try {
    return parse_navigator_config(text.str(), base);
  } catch (const ConfigError& e) {
    throw ConfigError(e.key_path(), e.problem() + " (in " + file.string() + ")");
  }
}

NavigatorConfig apply_overrides(const NavigatorConfig& config, std::span<const std::string> assignments) {
  NavigatorConfig updated = config;
  for (const std::string& assignment : assignments) {
    const std::size_t equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw ConfigError("--set", "expected key.path=value (e.g. avoidance.d0=0.7), got '" + assignment + "'");
    }
    set_parameter(updated, std::string_view(assignment).substr(0, equals), std::string_view(assignment).substr(equals + 1));
  }
  validate(updated);
  return updated;
}

}  // namespace vsnav::navigation
