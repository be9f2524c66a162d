// Every path of the repository that README.md and docs/*.md name exists, so that a file that
// moves or goes cannot leave the docs pointing at it. A path is named
//   - by a link, [text](path), relative to the doc's directory;
//   - in backticks or in the text, starting at a directory of the repository's root
//     (`core/src/lanes/lane_plants.hpp`, docs/ADAPTIVE.md), as a file, a directory, a glob
//     (`core/src/lanes/isa/*.cpp`), a unit without its extension (`core/src/ofc_loop_matrix`: .cpp
//     or .hpp) or a public header as it is included (`spec/computation.hpp`:
//     spec/include/bikeofc/spec/computation.hpp);
//   - in backticks as a file name alone (`lane_plants.hpp`), which some file must have.
// Paths of an installation or a build tree (`share/man/man1`, `build/bench/trial_bench`) start
// at no directory of the repository and are not checked.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "doc_text.hpp"

namespace {

using bikeofc::docs::source_tree;

std::regex glob_regex(const std::string& glob) {
  std::string pattern;
  for (const char c : glob) {
    if (c == '*') {
      pattern += "[^/]*";
    } else {
      if (std::string("\\^$.|?+()[]{}").find(c) != std::string::npos) pattern += '\\';
      pattern += c;
    }
  }
  return std::regex(pattern);
}

bool is_file_or_directory(const std::string& path) {
  const auto& tree = source_tree();
  return tree.files.contains(path) || tree.directories.contains(path);
}

bool matches_a_file(const std::string& glob, const std::set<std::string>& names) {
  const auto expression = glob_regex(glob);
  return std::any_of(names.begin(), names.end(),
                     [&](const std::string& name) { return std::regex_match(name, expression); });
}

/// Whether `path`, from the root, names a file or directory in one of the forms above.
bool names_a_path(std::string path) {
  while (path.size() > 1 && path.back() == '/') path.pop_back();
  if (path.find('*') != std::string::npos) return matches_a_file(path, source_tree().files);
  std::vector<std::string> forms = {path};
  const auto slash = path.find('/');
  if (slash != std::string::npos) {
    forms.push_back(path.substr(0, slash) + "/include/bikeofc/" + path);
  }
  for (const auto& form : std::vector<std::string>(forms)) {
    forms.push_back(form + ".cpp");
    forms.push_back(form + ".hpp");
  }
  return std::any_of(forms.begin(), forms.end(), is_file_or_directory);
}

bool starts_at_the_root(const std::string& path) {
  return source_tree().top_directories.contains(path.substr(0, path.find('/'))) &&
         path.find('/') != std::string::npos;
}

/// A file name with an extension of the repository's sources or docs (not an output such as
/// a .csv or .png that a command writes).
bool is_a_file_name(const std::string& token) {
  static const std::regex name(
      R"([\w*@.+-]*\w\.(cpp|hpp|h|in|sql|idl|cmake|py|pyi|sh|html|md|json|tsv|xml|env|h2m|dict))");
  return token.find('/') == std::string::npos && std::regex_match(token, name);
}

struct Stale {
  std::string doc;
  std::size_t line;
  std::string path;
};

std::size_t line_of(const std::string& text, std::size_t offset) {
  return 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + offset, '\n'));
}

std::vector<Stale> stale_paths(const std::string& doc) {
  namespace fs = std::filesystem;
  const std::string text = bikeofc::docs::source_text(doc);
  const std::string directory = fs::path(doc).parent_path().generic_string();
  std::vector<Stale> stale;
  const auto check = [&](std::size_t offset, const std::string& path, bool named) {
    if (!named) stale.push_back({doc, line_of(text, offset), path});
  };
  // Links.
  static const std::regex link(R"(\]\(([^)\s]+)\))");
  for (auto m = std::sregex_iterator(text.begin(), text.end(), link); m != std::sregex_iterator();
       ++m) {
    std::string target = (*m)[1];
    target = target.substr(0, target.find('#'));
    if (target.empty() || target.find("://") != std::string::npos ||
        target.starts_with("mailto:")) {
      continue;
    }
    const auto path = (fs::path(directory) / target).lexically_normal().generic_string();
    check(static_cast<std::size_t>(m->position(1)), target, is_file_or_directory(path));
  }
  // Backticks; the text between them is blanked for the search of paths in the text.
  std::string prose = text;
  static const std::regex code(R"(`([^`\n]+)`)");
  for (auto m = std::sregex_iterator(text.begin(), text.end(), code); m != std::sregex_iterator();
       ++m) {
    const std::string token = (*m)[1];
    const auto offset = static_cast<std::size_t>(m->position(1));
    std::fill(prose.begin() + static_cast<long>(offset),
              prose.begin() + static_cast<long>(offset + token.size()), ' ');
    if (token.find_first_of(" \t=:<>~{}") != std::string::npos) continue;
    if (starts_at_the_root(token)) {
      check(offset, token, names_a_path(token));
    } else if (is_a_file_name(token)) {
      check(offset, token,
            token.find('*') != std::string::npos ? matches_a_file(token, source_tree().file_names)
                                                 : source_tree().file_names.contains(token));
    }
  }
  // Paths in the text: a word that starts at a directory of the root and has a slash.
  static const std::regex word(R"((^|[\s(,;"'])([.\w][\w@.+*/-]*\w/?)(?=[\s).,;:"']|$))");
  for (auto m = std::sregex_iterator(prose.begin(), prose.end(), word); m != std::sregex_iterator();
       ++m) {
    const std::string token = (*m)[2];
    if (starts_at_the_root(token)) {
      check(static_cast<std::size_t>(m->position(2)), token, names_a_path(token));
    }
  }
  return stale;
}

std::vector<std::string> docs_files() {
  std::vector<std::string> docs = {"README.md"};
  for (const auto& file : source_tree().files) {
    if (file.starts_with("docs/") && file.ends_with(".md") &&
        file.find('/', 5) == std::string::npos) {
      docs.push_back(file);
    }
  }
  return docs;
}

TEST(ArchitectureFacts, EveryPathTheDocsNameExists) {
  const auto docs = docs_files();
  ASSERT_TRUE(std::find(docs.begin(), docs.end(), "docs/ARCHITECTURE.md") != docs.end());
  std::string report;
  for (const auto& doc : docs) {
    for (const auto& [file, line, path] : stale_paths(doc)) {
      report += file + ":" + std::to_string(line) + ": " + path + "\n";
    }
  }
  EXPECT_EQ(report, "") << "paths that the docs name and the tree does not have";
}

// The check itself: paths that are not there are found, in each form.
TEST(ArchitectureFacts, APathThatIsNotThereIsFound) {
  EXPECT_TRUE(names_a_path("core/src/lanes/lane_plants.hpp"));
  EXPECT_TRUE(names_a_path("core/src/ofc_loop_matrix"));
  EXPECT_TRUE(names_a_path("spec/computation.hpp"));
  EXPECT_TRUE(names_a_path("core/src/lanes/isa/*.cpp"));
  EXPECT_TRUE(names_a_path("tests/docs/"));
  EXPECT_FALSE(names_a_path("core/src/scalar_trial.cpp"));
  EXPECT_FALSE(names_a_path("cli/stability_rate"));
  EXPECT_FALSE(names_a_path("core/src/lanes/isa/*.hpp"));
  EXPECT_TRUE(starts_at_the_root("cli/commands/main.cpp"));
  EXPECT_FALSE(starts_at_the_root("share/man/man1"));
  EXPECT_FALSE(starts_at_the_root("build/bench/trial_bench"));
  EXPECT_TRUE(is_a_file_name("lane_plants.hpp"));
  EXPECT_FALSE(is_a_file_name("experiment-ID.csv"));
}

}  // namespace
