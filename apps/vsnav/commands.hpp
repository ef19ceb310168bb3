// The subcommands of `vsnav`, one file each (DESIGN.md's command line). main.cpp calls every
// function here once, in the order the help lists them.
#pragma once

#include "command.hpp"

namespace vsnav::cli {

}  // namespace vsnav::cli
