// Every numeric option of every program refuses a value that is not a finite number (issue
// 28): CLI11 reads "nan" and "inf" into a double and its range check lets NaN through
// (`--timeout nan` waited "within -922 s"). The options are found in each command's --help,
// so an option added later is covered too. Also `run --db` in a directory that does not exist.

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <set>
#include <sstream>

#include "cli_process.hpp"

namespace {

/// The options of a --help text whose value is a floating-point number.
std::vector<std::string> float_options(const std::string& help) {
  static const std::regex option(R"(^\s+(?:-\w,\s*)?(--[\w-]+)(?:,[^ ]+)?\s+FLOAT)");
  std::vector<std::string> names;
  std::istringstream lines(help);
  for (std::string line; std::getline(lines, line);) {
    std::smatch match;
    if (std::regex_search(line, match, option)) names.push_back(match[1]);
  }
  return names;
}

/// The subcommands that `bikeofc --help` lists: the entries of its groups, which follow the
/// options and end where the exit statuses begin.
std::vector<std::string> subcommands(const std::string& help) {
  std::vector<std::string> names;
  const auto options = help.find("Options:");
  const auto groups = help.find("\n\n", options == std::string::npos ? 0 : options);
  if (options == std::string::npos || groups == std::string::npos) return names;
  std::istringstream lines(help.substr(groups, help.find("Exit status") - groups));
  static const std::regex entry(R"(^  ([a-z][a-z-]*)\s{2,})");
  for (std::string line; std::getline(lines, line);) {
    std::smatch match;
    if (std::regex_search(line, match, entry)) names.push_back(match[1]);
  }
  return names;
}

void expect_refused(const std::string& program, const std::string& command,
                    const std::string& option, const std::string& value) {
  const Output run = run_program(program, command + " " + option + " " + value);
  EXPECT_EQ(run.exit_code, 2) << program << " " << command << " " << option << " " << value << ":\n"
                              << run.text;
  EXPECT_NE(run.text.find(option), std::string::npos) << run.text;
  EXPECT_NE(run.text.find("not a finite number"), std::string::npos)
      << program << " " << command << " " << option << " " << value << ":\n"
      << run.text;
}

TEST(NumericOptions, EveryFloatingPointOptionOfBikeofcRefusesNan) {
  const std::vector<std::string> commands = subcommands(run_bikeofc("--help").text);
  ASSERT_GT(commands.size(), 10u);
  std::size_t checked = 0;
  for (const std::string& command : commands) {
    for (const std::string& option : float_options(run_bikeofc(command + " --help").text)) {
      // Both spellings, one per option: a process per option is what the test costs.
      expect_refused(BIKEOFC_TEST_CLI, command, option, checked % 2 == 0 ? "nan" : "-NaN");
      ++checked;
    }
  }
  std::cout << checked << " floating-point options of " << commands.size() << " commands\n";
  EXPECT_GT(checked, 20u);  // trial, model, stability, submit, status, ... have many
}

TEST(NumericOptions, TheServicesFloatingPointOptionsRefuseNanToo) {
  std::size_t checked = 0;
  for (const std::string program : {BIKEOFC_TEST_COORDINATOR, BIKEOFC_TEST_WORKER}) {
    for (const std::string& option : float_options(run_program(program, "--help").text)) {
      expect_refused(program, "--db x.db", option, "nan");
      ++checked;
    }
  }
  // --deadline-floor, --deadline-cap, --deadline-factor (--presence-listen is hidden).
  EXPECT_GE(checked, 3u);
  const Output factor =
      run_program(BIKEOFC_TEST_COORDINATOR, "--db x.db --deadline-factor nan --domain 1");
  EXPECT_EQ(factor.exit_code, 2) << factor.text;
  EXPECT_NE(factor.text.find("FLOAT in [1 - 1000]"), std::string::npos)
      << "names the allowed range: " << factor.text;
  const Output listen = run_program(BIKEOFC_TEST_COORDINATOR, "--db x.db --presence-listen nan");
  EXPECT_EQ(listen.exit_code, 2) << listen.text;
}

TEST(NumericOptions, TimeoutNanIsRefusedNamingTheRange) {
  const Output run = run_bikeofc("status --domain 1 --timeout nan");
  EXPECT_EQ(run.exit_code, 2) << run.text;
  EXPECT_NE(run.text.find("--timeout"), std::string::npos) << run.text;
  EXPECT_NE(run.text.find("Value nan is not a finite number"), std::string::npos) << run.text;
  EXPECT_EQ(run.text.find("-922"), std::string::npos) << run.text;
}

TEST(RunDatabase, ADatabaseInADirectoryThatDoesNotExistIsRefusedSayingSo) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "bikeofc-no-such-dir";
  std::filesystem::remove_all(dir);
  const std::string spec = std::string(BIKEOFC_TEST_SCHEMAS) + "/examples/quick.json";
  for (const std::string& command : {"run " + spec, std::string("resume 1")}) {
    const Output run = run_bikeofc(command + " --db " + (dir / "x.db").string() + " --quiet");
    EXPECT_EQ(run.exit_code, 2) << run.text;
    EXPECT_NE(run.text.find("the directory " + dir.string() + " does not exist"), std::string::npos)
        << run.text;
    EXPECT_FALSE(std::filesystem::exists(dir));
  }
}

}  // namespace
