#pragma once
// Runs the `vsnav` binary as a user would and interrupts it with a signal once it got far enough, for the CLI
// tests of "nothing lost" (docs/reliability.md). The test executable must define VSNAV_EXECUTABLE.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace vsnav::testutil {

// Starts vsnav with `arguments` (its output to `log`), waits until `ready` holds (at most 60 s), sends `signal`
// and returns the exit status.
template <typename Ready>
inline int interrupt_vsnav(const std::vector<std::string>& arguments, const std::filesystem::path& log, Ready ready,
                           int signal) {
  std::vector<std::string> argv_text{VSNAV_EXECUTABLE};
  argv_text.insert(argv_text.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& text : argv_text) {
    argv.push_back(text.data());
  }
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    ADD_FAILURE() << "could not start " << argv[0];
    return -1;
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!ready() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_TRUE(ready()) << "vsnav did not get far enough to be interrupted";
  kill(pid, signal);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace vsnav::testutil
