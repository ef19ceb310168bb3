// `vsnav experiment NAME [--out DIR]` and `vsnav experiment --list`: the reproductions of the thesis's
// figures (vsnav::experiments does the work; this file only parses and prints).

#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "vsnav/error.hpp"
#include "vsnav/experiments/experiment.hpp"

namespace vsnav::cli {

namespace {

struct ExperimentOptions {
  std::string name;
  std::string out_dir;
  bool list = false;
};

std::string names_for_help() {
  std::string text;
  for (const experiments::ExperimentInfo& info : experiments::experiment_list()) {
    text += "\n  " + info.name + ": " + info.description;
  }
  return text;
}

}  // namespace

void add_experiment_command(CLI::App& app, Dispatch& dispatch) {
  CLI::App* command = app.add_subcommand(
      "experiment",
      "Reproduce a figure of the thesis in simulation: writes CSV time series, PNG plots and summary.json "
      "(with the issue's targets checked) into --out.");
  command->footer("Experiments:" + names_for_help());
  auto options = std::make_shared<ExperimentOptions>();
  command->add_option("name", options->name, "Which experiment (see --list)");
  command->add_option("--out", options->out_dir, "Output directory (default: out/<NAME>)");
  command->add_flag("--list", options->list, "List the experiments and what each reproduces");
  on_selected(*command, dispatch, options, [](const ExperimentOptions& o) {
    if (o.list) {
      for (const experiments::ExperimentInfo& info : experiments::experiment_list()) {
        std::cout << info.name << "\n    " << info.description << "\n";
      }
      return kExitSuccess;
    }
    if (o.name.empty()) {
      throw InputError("name an experiment, e.g. 'vsnav experiment avoidance-path-following', or list them with "
                       "'vsnav experiment --list'");
    }
    const std::string out_dir = o.out_dir.empty() ? "out/" + o.name : o.out_dir;
    const experiments::ExperimentOutcome outcome = experiments::run_experiment(o.name, out_dir);
    for (const std::string& line : outcome.report_lines) {
      std::cout << line << "\n";
    }
    std::cout << "targets: " << (outcome.targets_met ? "all met" : "NOT all met (see summary.json)") << "\n";
    std::cout << "wrote:";
    for (const auto& file : outcome.files) {
      std::cout << " " << file.string();
    }
    std::cout << "\n";
    return kExitSuccess;
  });
}

}  // namespace vsnav::cli
