// The command line's conventions: --version names the core and its build; a mistyped
// subcommand gets the closest names and exit code 2.

#include <gtest/gtest.h>

#include <regex>

#include "cli_process.hpp"

namespace {

TEST(CommandLine, VersionNamesTheCoreVersionTheBuildFlagsAndTheProtocol) {
  const Output run = run_bikeofc("--version");
  EXPECT_EQ(run.exit_code, 0) << run.text;
  EXPECT_TRUE(
      std::regex_search(run.text, std::regex("core [0-9]+\\.[0-9]+\\.[0-9]+\\+[0-9a-f]{16}\n")))
      << run.text;
  EXPECT_NE(run.text.find("build flags "), std::string::npos) << run.text;
  EXPECT_NE(run.text.find("-ffp-contract=off"), std::string::npos) << run.text;
  EXPECT_NE(run.text.find("DDS protocol "), std::string::npos) << run.text;
}

TEST(CommandLine, AMistypedSubcommandGetsTheClosestNamesAndExitCode2) {
  const Output rn = run_bikeofc("rn spec.json");
  EXPECT_EQ(rn.exit_code, 2);
  EXPECT_NE(rn.text.find("'rn' is not a command. Did you mean 'run'?"), std::string::npos)
      << rn.text;
  const Output stat = run_bikeofc("stat");
  EXPECT_NE(stat.text.find("Did you mean 'status'?"), std::string::npos) << stat.text;
  const Output nothing_close = run_bikeofc("frobnicate");
  EXPECT_EQ(nothing_close.exit_code, 2);
  EXPECT_EQ(nothing_close.text.find("Did you mean"), std::string::npos) << nothing_close.text;
}

}  // namespace
