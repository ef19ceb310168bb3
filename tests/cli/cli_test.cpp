// Runs the installed-layout `vsnav` binary as a user would and checks what it prints and returns.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "support/run_vsnav.hpp"
#include "vsnav/version.hpp"

namespace {

using ::testing::HasSubstr;
using ::testing::Not;

using Outcome = vsnav::testutil::CliOutcome;
using vsnav::testutil::run_vsnav;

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
