#include "vsnav/experiments/setting_overrides.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <string>
#include <variant>
#include <vector>

#include "vsnav/error.hpp"

namespace vsnav::experiments {

namespace {

using Step = std::variant<std::string, std::size_t>;  // a map key or a list index

// "a.b[2].c" as {a, b, 2, c}; ConfigError for anything malformed.
std::vector<Step> parse_key_path(const std::string& path) {
  std::vector<Step> steps;
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      const std::string digits = close == std::string::npos ? "" : path.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) {
        throw ConfigError(path, "a list index is written [N] with a whole number N ≥ 0");
      }
      steps.emplace_back(static_cast<std::size_t>(std::stoull(digits)));
      i = close + 1;
      if (i < path.size() && path[i] == '.') {
        ++i;
      }
      continue;
    }
    const std::size_t end = path.find_first_of(".[", i);
    const std::string key = path.substr(i, end == std::string::npos ? std::string::npos : end - i);
    if (key.empty()) {
      throw ConfigError(path, "an empty key in the path (write it as section.key or list[0].key)");
    }
    steps.emplace_back(key);
    i = end == std::string::npos ? path.size() : (path[end] == '.' ? end + 1 : end);
  }
  return steps;
}

// Sets the entry at steps[k..] under `node` (a handle that shares the document) to `value`.
void set_at(YAML::Node node, const std::vector<Step>& steps, std::size_t k, const YAML::Node& value,
            const std::string& path) {
  const bool last = k + 1 == steps.size();
  if (const auto* key = std::get_if<std::string>(&steps[k])) {
    if (node.IsDefined() && !node.IsMap() && !node.IsNull()) {
      throw ConfigError(path, "'" + *key + "' is looked up in something that is not a map");
    }
    if (last) {
      node[*key] = value;
      return;
    }
    set_at(node[*key], steps, k + 1, value, path);
    return;
  }
  const std::size_t index = std::get<std::size_t>(steps[k]);
  if (!node.IsSequence()) {
    throw ConfigError(path, "[" + std::to_string(index) + "] indexes something that is not a list");
  }
  if (index >= node.size()) {
    throw ConfigError(path, "[" + std::to_string(index) + "] is past the end of a list of " +
                                std::to_string(node.size()));
  }
  if (last) {
    node[index] = value;
    return;
  }
  set_at(node[index], steps, k + 1, value, path);
}

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  const auto last = text.find_last_not_of(" \t");
  return first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
}

}  // namespace

std::string apply_setting_overrides(const std::string& yaml_text, std::span<const std::string> settings) {
  if (settings.empty()) {
    return yaml_text;
  }
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError("(file)", "not valid YAML: " + e.msg + " at line " + std::to_string(e.mark.line + 1));
  }
  for (const std::string& setting : settings) {
    const std::size_t equals = setting.find('=');
    const std::string path = equals == std::string::npos ? "" : trim(setting.substr(0, equals));
    const std::string value_text = equals == std::string::npos ? "" : trim(setting.substr(equals + 1));
    if (path.empty() || value_text.empty()) {
      throw InputError("--set: expected KEY=VALUE, e.g. mission.timeout_s=30 or world.obstacles[0].box.center=[3,0], "
                       "got '" + setting + "'");
    }
    YAML::Node value;
    try {
      value = YAML::Load(value_text);
    } catch (const YAML::Exception& e) {
      throw ConfigError(path, "the value '" + value_text + "' is not YAML: " + e.msg);
    }
    set_at(root, parse_key_path(path), 0, value, path);
  }
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

}  // namespace vsnav::experiments
