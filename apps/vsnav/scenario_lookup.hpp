// Where `vsnav run` and `vsnav batch` find a scenario file given on the command line: as a path from the
// current directory, else in the scenarios vsnav installs (share/vsnav/scenarios beside the binary's bin/, then
// the configured install prefix), also without its .yaml ending or its scenarios/ folder (`vsnav run corridor`).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace vsnav::cli {

/// The folders searched after the current directory, in order.
std::vector<std::filesystem::path> installed_scenario_dirs();

/// The file `given` names; InputError listing the places looked at when there is none.
std::filesystem::path find_scenario_file(const std::string& given);

}  // namespace vsnav::cli
