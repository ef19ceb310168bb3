// Runs the installed-layout `vsnav` binary as a user would and checks what it prints and returns.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <memory>
#include <string>

#include "vsnav/version.hpp"

namespace {

using ::testing::HasSubstr;
using ::testing::Not;

struct Outcome {
  int exit_code;
  std::string output;  // stdout and stderr together
};

Outcome run_vsnav(const std::string& arguments) {
  const std::string command = std::string("'") + VSNAV_EXECUTABLE + "' " + arguments + " 2>&1";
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

TEST(Cli, VersionPrintsTheProjectVersion) {
  const Outcome outcome = run_vsnav("--version");
  EXPECT_EQ(outcome.exit_code, 0);
  EXPECT_THAT(outcome.output, HasSubstr("vsnav " + std::string(vsnav::version)));
}

TEST(Cli, HelpExplainsTheToolAndItsExitCodes) {
  const Outcome outcome = run_vsnav("--help");
  EXPECT_EQ(outcome.exit_code, 0);
  EXPECT_THAT(outcome.output, HasSubstr("reference image of a poster"));
  EXPECT_THAT(outcome.output, HasSubstr("--version"));
  EXPECT_THAT(outcome.output, HasSubstr("Exit codes"));
}

TEST(Cli, NoArgumentsShowsTheHelp) {
  const Outcome outcome = run_vsnav("");
  EXPECT_EQ(outcome.exit_code, 0);
  EXPECT_THAT(outcome.output, HasSubstr("Usage"));
}

TEST(Cli, UnknownSubcommandIsAUsageError) {
  const Outcome outcome = run_vsnav("frobnicate");
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_THAT(outcome.output, HasSubstr("frobnicate"));
  EXPECT_THAT(outcome.output, HasSubstr("vsnav --help"));
}

TEST(Cli, UnknownOptionIsAUsageError) {
  const Outcome outcome = run_vsnav("--frobnicate");
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_THAT(outcome.output, HasSubstr("--frobnicate"));
  EXPECT_THAT(outcome.output, Not(HasSubstr("internal error")));
}

}  // namespace
