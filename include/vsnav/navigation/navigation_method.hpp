#pragma once

// The navigation methods that `vsnav batch --method` compares: the full system and the baselines
// obtained by switching parts of it off or exchanging them.

#include <string>
#include <string_view>
#include <vector>

#include "vsnav/navigation/navigator_config.hpp"

namespace vsnav::navigation {

/// "full", "no-avoidance", "no-loss-handling", "straight-line", "potential-field", "stop-at-each-key".
const std::vector<std::string>& navigation_method_names();

/// `config` turned into the named method:
///   full              as given;
///   no-avoidance      visual servoing alone: no avoidance and no collision stop (avoidance.enabled = false);
///   no-loss-handling  avoidance, but servoing stops when the target is lost (memory.loss_handling = false);
///   straight-line     avoidance ends by the thesis's straight-line rule (avoidance.deactivation);
///   potential-field   the potential field instead of envelope following (avoidance.method);
///   stop-at-each-key  a route's key views each docked at before the next leg (route.dock_at_each_key): the naive
///                     chain of single missions; the same as full for a mission to one goal.
/// Throws ConfigError (`method`) listing the names for an unknown one.
NavigatorConfig with_method(const NavigatorConfig& config, std::string_view method);

}  // namespace vsnav::navigation
