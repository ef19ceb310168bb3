// The subcommands of `vsnav`, one file each (DESIGN.md's command line). main.cpp calls every
// function here once, in the order the help lists them.
#pragma once

#include "command.hpp"

namespace vsnav::cli {

// vsnav homography REF CUR [--model planar|planar-refit|full] [--features NAME] [--json]
void add_homography_command(CLI::App& app, Dispatch& dispatch);

// vsnav track REF --corners x1,y1,...,x4,y4 (--video FILE | --frames GLOB) [--out FILE.csv]
void add_track_command(CLI::App& app, Dispatch& dispatch);

// vsnav features-eval [--images DIR] [--out DIR]
void add_features_eval_command(CLI::App& app, Dispatch& dispatch);

}  // namespace vsnav::cli
