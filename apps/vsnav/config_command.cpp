// `vsnav config [SECTION] [--config FILE] [--set KEY=VALUE]... [--keys | --markdown]`: the navigator's parameters
// from their one table (navigation_parameters.hpp): as a YAML file to start a configuration from, as a list of
// keys, or as the docs' Markdown tables.

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "vsnav/navigation/navigation_parameters.hpp"

namespace vsnav::cli {

namespace {

struct ConfigOptions {
  std::string section;  // "": every parameter
  std::string config_file;
  std::vector<std::string> settings;
  bool keys = false;
  bool markdown = false;
};

// One level of the YAML map the dotted keys make, in the table's order.
struct YamlNode {
  std::string name;
  const ParameterBinding<navigation::NavigatorConfig>* binding = nullptr;
  std::vector<YamlNode> children;

  YamlNode& child(const std::string& child_name) {
    for (YamlNode& node : children) {
      if (node.name == child_name) {
        return node;
      }
    }
    children.push_back({child_name, nullptr, {}});
    return children.back();
  }
};

void write_yaml(const YamlNode& node, const navigation::NavigatorConfig& config, int depth, std::ostream& out) {
  const std::string indent(static_cast<std::size_t>(2 * depth), ' ');
  for (const YamlNode& child : node.children) {
    if (child.binding) {
      const auto& binding = *child.binding;
      out << indent << child.name << ": " << binding.show(config) << "  # "
          << (binding.unit.empty() || binding.unit == "1" ? "" : "[" + binding.unit + "] ") << binding.range << ": "
          << binding.meaning << "\n";
    } else {
      out << indent << child.name << ":\n";
      write_yaml(child, config, depth + 1, out);
    }
  }
}

int run_config(const ConfigOptions& options) {
  navigation::NavigatorConfig config;
  if (!options.config_file.empty()) {
    config = navigation::load_navigator_config(options.config_file, config);
  }
  config = navigation::apply_overrides(config, options.settings);
  const ParameterTable<navigation::NavigatorConfig>& table = navigation::navigator_parameters();
  std::vector<const ParameterBinding<navigation::NavigatorConfig>*> shown;
  for (const auto& binding : table.bindings()) {
    if (table.in_section(binding.key, options.section)) {
      shown.push_back(&binding);
    }
  }
  if (shown.empty()) {
    throw ConfigError(options.section, "no navigator parameter in this section (vsnav config --keys lists them)");
  }
  if (options.keys) {
    for (const auto* binding : shown) {
      std::cout << binding->key << "\n";
    }
    return kExitSuccess;
  }
  if (options.markdown) {
    const bool defaults = options.config_file.empty() && options.settings.empty();
    std::cout << table.markdown(config, "", options.section, defaults ? "default" : "value");
    return kExitSuccess;
  }
  YamlNode root;
  for (const auto* binding : shown) {
    YamlNode* node = &root;
    std::string_view rest = binding->key;
    for (std::size_t dot = rest.find('.'); dot != std::string_view::npos; dot = rest.find('.')) {
      node = &node->child(std::string(rest.substr(0, dot)));
      rest.remove_prefix(dot + 1);
    }
    node->child(std::string(rest)).binding = binding;
  }
  std::cout << "# The navigator's parameters (a scenario's navigator: section, or a file for --config FILE).\n";
  write_yaml(root, config, 0, std::cout);
  return kExitSuccess;
}

}  // namespace

void add_config_command(CLI::App& app, Dispatch& dispatch) {
  auto options = std::make_shared<ConfigOptions>();
  CLI::App* command = app.add_subcommand(
      "config",
      "Print the navigator's parameters: every key with its value, unit, range and meaning, as a YAML map that "
      "--config FILE reads back (the defaults, or FILE and --set applied).");
  command->add_option("SECTION", options->section,
                      "Only the keys under this section (avoidance, laser.merge, tracker.detector); default: all");
  command->add_option("--config", options->config_file, "Navigator parameters to start from (a YAML map)")
      ->check(CLI::ExistingFile);
  command->add_option("--set", options->settings, "Change one parameter: KEY=VALUE (avoidance.d0=0.7). Repeatable");
  command->add_flag("--keys", options->keys, "Only the keys, one per line");
  command->add_flag("--markdown", options->markdown,
                    "A Markdown table (key, default, unit, range, meaning): the parameter tables of docs/*.md");
  command->footer("Exit codes: 0 printed, 2 a bad file, key or value (the message names the key).");
  on_selected(*command, dispatch, options, run_config);
}

}  // namespace vsnav::cli
