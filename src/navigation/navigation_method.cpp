#include "vsnav/navigation/navigation_method.hpp"

#include "vsnav/error.hpp"

namespace vsnav::navigation {

const std::vector<std::string>& navigation_method_names() {
  static const std::vector<std::string> names{"full",          "no-avoidance",    "no-loss-handling",
                                              "straight-line", "potential-field", "stop-at-each-key",
                                              "static-obstacles"};
  return names;
}

NavigatorConfig with_method(const NavigatorConfig& config, std::string_view method) {
  NavigatorConfig variant = config;
  if (method == "full") {
    return variant;
  }
  if (method == "no-avoidance") {
    variant.avoidance.enabled = false;
  } else if (method == "no-loss-handling") {
    variant.memory.loss_handling = false;
  } else if (method == "straight-line") {
    variant.avoidance.deactivation = DeactivationRule::straight_line;
  } else if (method == "potential-field") {
    variant.avoidance.method = AvoidanceMethod::potential_field;
  } else if (method == "stop-at-each-key") {
    variant.route.dock_at_each_key = true;
  } else if (method == "static-obstacles") {
    variant.tracking.enabled = false;
  } else {
    std::string known;
    for (const std::string& name : navigation_method_names()) {
      known += (known.empty() ? "" : ", ") + name;
    }
    throw ConfigError("method", "unknown navigation method '" + std::string(method) + "' (known: " + known + ")");
  }
  return variant;
}

}  // namespace vsnav::navigation
