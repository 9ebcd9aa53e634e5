#include <gtest/gtest.h>

#include "tests/e2e/cli_runner.h"

namespace millimap {
namespace {

using testing::RunMillimap;

TEST(Cli, VersionPrintsVersionAndGitHash) {
  const auto r = RunMillimap("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("millimap 0."), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(git "), std::string::npos) << r.output;
}

TEST(Cli, HelpListsSubcommands) {
  const auto r = RunMillimap("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("selfcheck"), std::string::npos) << r.output;
}

TEST(Cli, SelfcheckPassesOnThisBuild) {
  const auto r = RunMillimap("selfcheck");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(Cli, BadUsageIsOneLineAndExitTwo) {
  for (const char* args : {"", "no-such-command", "selfcheck --no-such-flag"}) {
    const auto r = RunMillimap(args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.output;
    EXPECT_EQ(r.output.find("millimap: error: "), 0u) << r.output;
    EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << "more than one line: " << r.output;
  }
}

}  // namespace
}  // namespace millimap
