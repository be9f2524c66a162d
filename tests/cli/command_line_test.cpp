// The command line's conventions: --version names the core and its build, the same in every
// program; a mistyped subcommand or option gets the closest names and exit code 2.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <regex>
#include <string>
#include <vector>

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

TEST(CommandLine, EveryProgramPrintsTheSameVersion) {
  const Output cli = run_bikeofc("--version");
  for (const std::string& program :
       std::vector<std::string>{BIKEOFC_TEST_COORDINATOR, BIKEOFC_TEST_WORKER}) {
    FILE* pipe = popen((program + " --version 2>&1").c_str(), "r");
    std::string text;
    char buffer[1024];
    for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) text.append(buffer, n);
    const int status = pclose(pipe);
    EXPECT_EQ(WEXITSTATUS(status), 0) << program << ": " << text;
    const std::string name = program.substr(program.rfind('/') + 1);
    ASSERT_EQ(text.rfind(name + " ", 0), 0u) << text;
    // The same release, core, build flags and protocol as the command line's.
    EXPECT_EQ(text.substr(name.size()), cli.text.substr(std::string("bikeofc").size())) << text;
  }
}

TEST(CommandLine, AMistypedOptionGetsTheClosestNamesAndExitCode2) {
  const Output workers = run_bikeofc("run spec.json --wokers 2");
  EXPECT_EQ(workers.exit_code, 2);
  EXPECT_NE(workers.text.find("bikeofc run: unknown option '--wokers'. Did you mean '--workers'?"),
            std::string::npos)
      << workers.text;
  const Output speed = run_bikeofc("trial --speed-fracton 0.9");
  EXPECT_EQ(speed.exit_code, 2);
  EXPECT_NE(speed.text.find("Did you mean '--speed-fraction'?"), std::string::npos) << speed.text;
  const Output with_value = run_bikeofc("results 1 --formt=json");
  EXPECT_NE(with_value.text.find("unknown option '--formt'. Did you mean '--format'?"),
            std::string::npos)
      << with_value.text;
}

}  // namespace
