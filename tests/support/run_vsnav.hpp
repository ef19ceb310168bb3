// Runs the `vsnav` binary as a user would, for the CLI tests of every module. The test executable
// must define VSNAV_EXECUTABLE (the path of the built binary; tests/cli/CMakeLists.txt shows how).
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <memory>
#include <string>

namespace vsnav::testutil {

struct CliOutcome {
  int exit_code;
  std::string output;  // stdout and stderr together
};

// A command line run by the shell, with stderr joined to stdout.
inline CliOutcome run_shell(const std::string& command_line) {
  const std::string command = command_line + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) {
    ADD_FAILURE() << "could not run " << command;
    return {-1, {}};
  }
  std::string output;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe.get()) != nullptr) {
    output += buffer.data();
  }
  const int status = pclose(pipe.release());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

// `arguments` is pasted into a shell command line: quote paths that may hold spaces.
inline CliOutcome run_vsnav(const std::string& arguments) {
  return run_shell(std::string("'") + VSNAV_EXECUTABLE + "' " + arguments);
}

}  // namespace vsnav::testutil
