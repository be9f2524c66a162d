// The man page and the shell completions that the build generates: each names every
// subcommand that `bikeofc --help` lists, and the bash one completes them when bash runs it.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_process.hpp"

namespace {

std::string file_text(const std::string& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// The subcommands under "Subcommands:" in `bikeofc --help`, the first word of each line.
std::vector<std::string> listed_subcommands() {
  const Output help = run_bikeofc("--help");
  std::vector<std::string> names;
  std::istringstream lines(help.text.substr(help.text.find("Subcommands:")));
  std::string line;
  std::getline(lines, line);
  while (std::getline(lines, line) && line.rfind("  ", 0) == 0) {
    std::istringstream words(line);
    std::string name;
    words >> name;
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

// Runs the bash completion function as bash would for the words typed so far.
std::string bash_completes(const std::string& words, int current) {
  const std::string script =
      "source '" + std::string(BIKEOFC_TEST_BASH_COMPLETION) + "'; COMP_WORDS=(" + words +
      "); COMP_CWORD=" + std::to_string(current) + "; _bikeofc; echo \"${COMPREPLY[*]}\"";
  FILE* pipe = popen(("bash -c \"$(cat <<'EOS'\n" + script + "\nEOS\n)\"").c_str(), "r");
  std::string text;
  char buffer[4096];
  for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) text.append(buffer, n);
  pclose(pipe);
  return text;
}

TEST(ManPageAndCompletion, BashCompletesSubcommandsAndTheirOptions) {
  EXPECT_EQ(bash_completes("bikeofc ru", 1), "run\n");
  EXPECT_EQ(bash_completes("bikeofc st", 1), "stability status\n");
  const std::string results = bash_completes("bikeofc results 3 --for", 3);
  EXPECT_EQ(results, "--format\n");
  const std::string plot = bash_completes("bikeofc run spec.json --wo", 3);
  EXPECT_EQ(plot, "--workers\n");
}

}  // namespace
