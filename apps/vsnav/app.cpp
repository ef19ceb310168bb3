#include <string>

#include "commands.hpp"
#include "vsnav/version.hpp"

namespace vsnav::cli {

void configure_app(CLI::App& app, Dispatch& dispatch) {
  app.set_version_flag("--version", "vsnav " + std::string(vsnav::version));
  app.footer("Exit codes: 0 success, 1 mission failed, 2 bad input or usage, 3 internal error.");
  app.require_subcommand(0, 1);
  add_run_command(app, dispatch);
  add_replay_command(app, dispatch);
  add_batch_command(app, dispatch);
  add_homography_command(app, dispatch);
  add_track_command(app, dispatch);
  add_laser_command(app, dispatch);
  add_features_eval_command(app, dispatch);
  add_experiment_command(app, dispatch);
  add_world_command(app, dispatch);
  add_teach_command(app, dispatch);
  add_config_command(app, dispatch);
}

}  // namespace vsnav::cli
