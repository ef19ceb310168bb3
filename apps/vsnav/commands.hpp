// The subcommands of `vsnav`, one file each (DESIGN.md's command line). main.cpp calls every
// function here once, in the order the help lists them.
#pragma once

#include "command.hpp"

namespace vsnav::cli {

/// `vsnav laser SCAN_FILE`: the laser obstacle pipeline on recorded scans (laser_command.cpp).
void add_laser_command(CLI::App& app, Dispatch& dispatch);
/// `vsnav experiment NAME [--out DIR]`, `vsnav experiment --list` (experiment_command.cpp).
void add_experiment_command(CLI::App& app, Dispatch& dispatch);
// vsnav world: a scenario's map, camera view or laser scan (world_command.cpp).
void add_world_command(CLI::App& app, Dispatch& dispatch);

}  // namespace vsnav::cli
