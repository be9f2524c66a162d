// The man page and the shell completions that the build generates: each names every
// subcommand that `bikeofc --help` lists, and the bash one completes them when bash runs it.

#include <gtest/gtest.h>

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_process.hpp"
#include "file_text.hpp"
#include "stored_experiment.hpp"

namespace {

// The subcommands of `bikeofc --help`, listed in groups (a heading ending in ':', then the
// commands indented), the first word of each line; not the options, nor the exit codes.
std::vector<std::string> listed_subcommands() {
  const Output help = run_bikeofc("--help");
  std::vector<std::string> names;
  std::istringstream lines(help.text);
  std::string line;
  bool in_group = false;
  while (std::getline(lines, line)) {
    if (!line.empty() && line[0] != ' ') {
      in_group =
          line.back() == ':' && line != "Options:" && line.find("xit code") == std::string::npos;
      continue;
    }
    if (!in_group || line.rfind("  ", 0) != 0) continue;
    std::istringstream words(line);
    std::string name;
    words >> name;
    if (!name.empty() && name[0] != '-' && !std::isdigit(static_cast<unsigned char>(name[0])))
      names.push_back(name);
  }
  return names;
}

TEST(ManPageAndCompletion, HelpListsTheSubcommandsAndTheExitCodes) {
  const std::vector<std::string> names = listed_subcommands();
  EXPECT_GE(names.size(), 16u);
  EXPECT_NE(std::find(names.begin(), names.end(), "run"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "completion"), names.end());
  const Output help = run_bikeofc("--help");
  EXPECT_NE(help.text.find("  130  interrupted"), std::string::npos) << help.text;
}

TEST(ManPageAndCompletion, TheManPageMentionsEverySubcommandAndTheExitCodes) {
  const std::string page = file_text(BIKEOFC_TEST_MAN_PAGE);
  ASSERT_NE(page.find(".TH BIKEOFC \"1\""), std::string::npos) << page.substr(0, 400);
  for (std::string name : listed_subcommands()) {
    // roff spells a hyphen \-.
    if (const auto dash = name.find('-'); dash != std::string::npos) name.insert(dash, 1, '\\');
    std::string line = "\n";  // (built by appending: GCC 12 misreads "x" + s, -Wrestrict)
    line += name;
    line += '\n';
    EXPECT_NE(page.find(line), std::string::npos) << name;
  }
  EXPECT_NE(page.find("bad usage or bad input"), std::string::npos);
}

TEST(ManPageAndCompletion, TheCompletionScriptsListEverySubcommand) {
  const std::string bash = file_text(BIKEOFC_TEST_BASH_COMPLETION);
  const std::string zsh = file_text(BIKEOFC_TEST_ZSH_COMPLETION);
  ASSERT_EQ(zsh.rfind("#compdef bikeofc\n", 0), 0u) << zsh.substr(0, 200);
  for (const std::string& name : listed_subcommands()) {
    EXPECT_NE(bash.find(" " + name), std::string::npos) << name;
    EXPECT_NE(zsh.find("    '" + name + ":"), std::string::npos) << name;
    EXPECT_NE(zsh.find("    " + name + ")\n"), std::string::npos) << name;
  }
  // The scripts are the binary's own answer, not a copy that can fall behind.
  EXPECT_EQ(bash, run_bikeofc("completion bash").text);
}

// Runs the bash completion function as bash would for the words typed so far; with
// `prefixed`, `words` starts with shell commands ending in "; " (e.g. setting PATH).
std::string bash_completes(std::string words, int current, bool prefixed = false) {
  std::string prefix;
  if (prefixed) {
    prefix = words.substr(0, words.rfind("; ") + 2);
    words = words.substr(prefix.size());
  }
  const std::string script =
      prefix + "source '" + std::string(BIKEOFC_TEST_BASH_COMPLETION) + "'; COMP_WORDS=(" + words +
      "); COMP_CWORD=" + std::to_string(current) + "; _bikeofc; echo \"${COMPREPLY[*]}\"";
  FILE* pipe = popen(("bash -c \"$(cat <<'EOS'\n" + script + "\nEOS\n)\"").c_str(), "r");
  std::string text;
  char buffer[4096];
  for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) text.append(buffer, n);
  pclose(pipe);
  return text;
}

TEST(ManPageAndCompletion, HelpGroupsTheCommands) {
  const Output help = run_bikeofc("--help");
  for (const char* group : {"Sweeps (the main job):", "A coordinator and its workers (over DDS):",
                            "One point, in process:", "Reference:"})
    EXPECT_NE(help.text.find(std::string("\n") + group + "\n"), std::string::npos) << group << "\n"
                                                                                   << help.text;
  EXPECT_EQ(help.text.find("Subcommands:"), std::string::npos) << "every command is in a group";
}

TEST(ManPageAndCompletion, EveryCommandAndServiceHasAPageWithEnvironmentAndExamples) {
  const std::string main_page = file_text(BIKEOFC_TEST_MAN_PAGE);
  for (const char* section : {".SH ENVIRONMENT", ".SH EXAMPLES", "BIKEOFC_DEPLOYMENT"})
    EXPECT_NE(main_page.find(section), std::string::npos) << section;
  const std::string directory =
      std::string(BIKEOFC_TEST_MAN_PAGE).substr(0, std::string(BIKEOFC_TEST_MAN_PAGE).rfind('/'));
  for (const std::string& name : listed_subcommands()) {
    const std::string page = file_text(directory + "/man/bikeofc-" + name + ".1");
    EXPECT_NE(page.find(".TH BIKEOFC-"), std::string::npos) << name;
    EXPECT_NE(page.find(".SH ENVIRONMENT"), std::string::npos) << name;
  }
  for (const char* service : {"coordinator", "worker"}) {
    const std::string page = file_text(directory + "/bikeofc-" + service + ".1");
    EXPECT_NE(page.find(".SH ENVIRONMENT"), std::string::npos) << service;
    EXPECT_NE(page.find(".SH EXAMPLES"), std::string::npos) << service;
    EXPECT_NE(page.find("\\-\\-version"), std::string::npos) << service;
  }
  for (const char* run : {"run", "results", "plot", "check"})
    EXPECT_NE(file_text(directory + "/man/bikeofc-" + run + ".1").find(".SH EXAMPLES"),
              std::string::npos)
        << run;
}

TEST(ManPageAndCompletion, BashCompletesOptionValuesAndExperimentIds) {
  EXPECT_EQ(bash_completes("bikeofc results 3 --format ''", 4), "table csv json jsonl\n");
  EXPECT_EQ(bash_completes("bikeofc trial --model ''", 3), "sdp bdp bikebot\n");
  EXPECT_EQ(bash_completes("bikeofc trial --integrator r", 3), "rk4\n");
  // An experiment id after `results`: the ids of the --db database (the built bikeofc asked).
  const StoredExperiment stored;
  const std::string cli = BIKEOFC_TEST_CLI;
  const std::string path = "PATH='" + cli.substr(0, cli.rfind('/')) + "':$PATH; ";
  EXPECT_EQ(bash_completes(path + "bikeofc results --db '" + stored.database() + "' ''", 4, true),
            "1 2\n");
}

TEST(ManPageAndCompletion, BashCompletesSubcommandsAndTheirOptions) {
  EXPECT_EQ(bash_completes("bikeofc ru", 1), "run\n");
  EXPECT_EQ(bash_completes("bikeofc st", 1), "status stability\n");
  const std::string results = bash_completes("bikeofc results 3 --for", 3);
  EXPECT_EQ(results, "--format\n");
  const std::string plot = bash_completes("bikeofc run spec.json --wo", 3);
  EXPECT_EQ(plot, "--workers\n");
}

}  // namespace
