// How a vsnav subcommand plugs into the command line. Each subcommand lives in its own file and
// defines one `add_<name>_command` function (declared in commands.hpp) that creates its CLI11
// subcommand, binds the options to a struct it owns, and hands main the action to run after parsing.
// main runs that action inside `run_action`, which maps errors to DESIGN.md's exit codes.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>

namespace vsnav::cli {

constexpr int kExitSuccess = 0;
constexpr int kExitMissionFailed = 1;
constexpr int kExitUsage = 2;
constexpr int kExitInternal = 3;

// What the parsed command line asks main to do: the chosen subcommand's action, or nothing.
struct Dispatch {
  std::function<int()> action;
};

// Makes `subcommand` store `action` in `dispatch` when it is selected on the command line. The
// options live in `state`, shared by the parser and the action, so that they outlive parsing.
template <typename State, typename Action>
void on_selected(CLI::App& subcommand, Dispatch& dispatch, std::shared_ptr<State> state, Action action) {
  subcommand.callback([&dispatch, state, action = std::move(action)] {
    dispatch.action = [state, action] { return action(*state); };
  });
}

// Runs `action` and turns what it throws into a message on stderr and an exit code:
// InputError / ConfigError → 2 (bad input), any other exception → 3 (internal error).
int run_action(const std::function<int()>& action);

}  // namespace vsnav::cli
