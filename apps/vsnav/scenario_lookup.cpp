#include "scenario_lookup.hpp"

#include <system_error>

#include "vsnav/error.hpp"

namespace vsnav::cli {

std::vector<std::filesystem::path> installed_scenario_dirs() {
  std::vector<std::filesystem::path> dirs;
  std::error_code error;
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    // <prefix>/bin/vsnav → <prefix>/share/vsnav/scenarios: the installed tree, wherever it was moved.
    dirs.push_back(executable.parent_path().parent_path() / "share" / "vsnav" / "scenarios");
  }
  const std::filesystem::path configured = std::filesystem::path(VSNAV_INSTALL_DATADIR) / "scenarios";
  if (dirs.empty() || dirs.front() != configured) {
    dirs.push_back(configured);
  }
  return dirs;
}

std::filesystem::path find_scenario_file(const std::string& given) {
  const std::filesystem::path path(given);
  if (std::filesystem::is_regular_file(path)) {
    return path;
  }
  std::vector<std::filesystem::path> names{path};
  if (path.extension() != ".yaml") {
    names.emplace_back(given + ".yaml");
  }
  // `scenarios/x.yaml` (the README's spelling, from the source tree) is `x.yaml` in the installed folder.
  if (!path.is_absolute() && path.has_parent_path() && path.parent_path() == "scenarios") {
    names.push_back(path.filename());
  }
  // Appended piece by piece: g++ 12 warns falsely (-Wrestrict) on "'" + string + "'" here.
  std::string looked = "'";
  looked += path.string();
  looked += "'";
  for (const std::filesystem::path& dir : installed_scenario_dirs()) {
    for (const std::filesystem::path& name : names) {
      if (name.is_absolute()) {
        continue;
      }
      const std::filesystem::path candidate = dir / name;
      if (std::filesystem::is_regular_file(candidate)) {
        return candidate;
      }
    }
    looked += ", '";
    looked += dir.string();
    looked += "'";
  }
  throw InputError("no scenario file '" + given + "' (looked in " + looked +
                   "); give a path to a YAML scenario (docs/sim.md) or the name of an installed one");
}

}  // namespace vsnav::cli
