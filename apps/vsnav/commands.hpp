// The subcommands of `vsnav`, one file each (DESIGN.md's command line). configure_app (app.cpp) calls every
// add_*_command once, in the order the help lists them; main.cpp and the command-line fuzz harness
// (fuzz/cli_fuzz.cpp) both build their parser with it.
#pragma once

#include "command.hpp"

namespace vsnav::cli {

/// What `vsnav --help` says vsnav is.
inline constexpr const char* kAppDescription =
    "vsnav drives a differential-drive robot to the pose where a reference image of a poster was taken, "
    "avoiding obstacles seen by a 2-D laser and surviving the loss of the poster from the camera's view.";

/// The whole command line on `app`: --version, the footer, and every subcommand, whose action goes to
/// `dispatch` when it is selected.
void configure_app(CLI::App& app, Dispatch& dispatch);

/// `vsnav run [SCENARIO] [--out DIR] [--seed N] [--set KEY=VALUE]... [--config FILE] [--method NAME] [--video]
/// [--quiet] [--bag FILE]`: the main job (run_command.cpp).
void add_run_command(CLI::App& app, Dispatch& dispatch);
/// `vsnav replay FILE.bag [--reference IMAGE --corners ...] [--out DIR]`: a bag through the navigator offline
/// (replay_command.cpp; needs ROS).
void add_replay_command(CLI::App& app, Dispatch& dispatch);
/// `vsnav batch (SUITE | --random N) --out DIR [--jobs J] [--shard I/N] [--method NAME]...`, `vsnav batch --merge
/// DIR... --out DIR` (batch_command.cpp).
void add_batch_command(CLI::App& app, Dispatch& dispatch);
/// `vsnav homography REF CUR [--model planar|planar-refit|full] [--features NAME] [--json]` (homography_command.cpp).
void add_homography_command(CLI::App& app, Dispatch& dispatch);
/// `vsnav track REF --corners x1,y1,...,x4,y4 (--video FILE | --frames GLOB) [--out FILE.csv]` (track_command.cpp).
void add_track_command(CLI::App& app, Dispatch& dispatch);
/// `vsnav laser SCAN_FILE`: the laser obstacle pipeline on recorded scans (laser_command.cpp).
void add_laser_command(CLI::App& app, Dispatch& dispatch);
/// `vsnav features-eval [--images DIR] [--out DIR]`: the Chapter 1 comparison (features_eval_command.cpp).
void add_features_eval_command(CLI::App& app, Dispatch& dispatch);
/// `vsnav experiment NAME [--out DIR]`, `vsnav experiment --list` (experiment_command.cpp).
void add_experiment_command(CLI::App& app, Dispatch& dispatch);
/// `vsnav world SCENARIO`: a scenario's map, camera view or laser scan (world_command.cpp).
void add_world_command(CLI::App& app, Dispatch& dispatch);
/// `vsnav teach SCENARIO [--out DIR]`: a route of key views taught in the simulator (teach_command.cpp).
void add_teach_command(CLI::App& app, Dispatch& dispatch);
/// `vsnav config [SECTION] [--config FILE] [--set KEY=VALUE]... [--keys | --markdown]`: the navigator's
/// parameters (config_command.cpp).
void add_config_command(CLI::App& app, Dispatch& dispatch);

}  // namespace vsnav::cli
