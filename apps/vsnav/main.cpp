// The vsnav command line: a thin layer that parses options and maps errors to exit codes
// (DESIGN.md: 0 success, 1 mission failed, 2 bad input or usage, 3 internal error).

#include <CLI/CLI.hpp>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "vsnav/version.hpp"

namespace {

using vsnav::cli::kExitSuccess;
using vsnav::cli::kExitUsage;

// CLI11 words an unknown subcommand as an unexpected argument; say what the user most likely meant.
void report_parse_error(const CLI::ParseError& error) {
  const std::string what = error.what();
  if (dynamic_cast<const CLI::ExtrasError*>(&error) != nullptr) {
    std::cerr << "vsnav: unknown command or argument (" << what << ")\n";
  } else {
    std::cerr << "vsnav: " << what << "\n";
  }
  std::cerr << "Run 'vsnav --help' for the commands and options.\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "vsnav drives a differential-drive robot to the pose where a reference image of a poster was taken, "
      "avoiding obstacles seen by a 2-D laser and surviving the loss of the poster from the camera's view.",
      "vsnav"};
  app.set_version_flag("--version", "vsnav " + std::string(vsnav::version));
  app.footer("Exit codes: 0 success, 1 mission failed, 2 bad input or usage, 3 internal error.");
  app.require_subcommand(0, 1);

  // Each subcommand (commands.hpp) registers itself here and leaves its action in `dispatch`.
  vsnav::cli::Dispatch dispatch;
  vsnav::cli::add_run_command(app, dispatch);
  vsnav::cli::add_replay_command(app, dispatch);
  vsnav::cli::add_batch_command(app, dispatch);
  vsnav::cli::add_homography_command(app, dispatch);
  vsnav::cli::add_track_command(app, dispatch);
  vsnav::cli::add_laser_command(app, dispatch);
  vsnav::cli::add_features_eval_command(app, dispatch);
  vsnav::cli::add_experiment_command(app, dispatch);
  vsnav::cli::add_world_command(app, dispatch);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    report_parse_error(e);
    return kExitUsage;
  }

  if (dispatch.action) {
    return vsnav::cli::run_action(dispatch.action);
  }
  // No subcommand given: show what there is.
  std::cout << app.help();
  return kExitSuccess;
}
