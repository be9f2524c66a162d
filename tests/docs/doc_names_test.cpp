// Every name of the code that ARCHITECTURE.md gives in backticks (`LaneOfcLaw`,
// `ResultStore::same_spec`, `kResultSchemaVersion`, `trial_rows`) is a word of the sources, so
// that a class, function, constant, table or column that is renamed or goes cannot stay in
// the architecture. A name is a run of letters, digits and underscores with an underscore or
// a capital after its first letter; the sources are every file of the tree but the docs
// (docs/, *.md), recorded data and this file.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <regex>
#include <set>
#include <string>
#include <unordered_set>

#include "doc_text.hpp"

namespace {

bool is_word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

void add_words(const std::string& text, std::unordered_set<std::string>& words) {
  std::size_t begin = 0;
  while (begin < text.size()) {
    while (begin < text.size() && !is_word_char(text[begin])) ++begin;
    auto end = begin;
    while (end < text.size() && is_word_char(text[end])) ++end;
    if (end > begin) words.insert(text.substr(begin, end - begin));
    begin = end;
  }
}

/// Images, and the recorded data of tests/golden, tests/reference and the fuzz corpus.
bool is_data(const std::string& file) {
  for (const char* extension : {".png", ".pdf", ".svg", ".ico", ".gz", ".db", ".tsv"}) {
    if (file.ends_with(extension)) return true;
  }
  return file.starts_with("tests/reference/") || file.starts_with("fuzz/corpus/");
}

const std::unordered_set<std::string>& source_words() {
  static const std::unordered_set<std::string> words = [] {
    std::unordered_set<std::string> all;
    for (const auto& file : bikeofc::docs::source_tree().files) {
      if (file.starts_with("docs/") || file == "tests/docs/doc_names_test.cpp" ||
          file.ends_with(".md") || is_data(file)) {
        continue;
      }
      add_words(bikeofc::docs::source_text(file), all);
    }
    return all;
  }();
  return words;
}

/// A name of the code rather than a word of prose: an underscore or a capital after the
/// first character.
bool looks_like_code(const std::string& word) {
  if (word.size() < 3 || std::isdigit(static_cast<unsigned char>(word[0]))) return false;
  for (std::size_t i = 1; i < word.size(); ++i) {
    if (word[i] == '_' || std::isupper(static_cast<unsigned char>(word[i]))) return true;
  }
  return false;
}

TEST(ArchitectureFacts, EveryNameOfTheCodeItGivesIsTheCodes) {
  const auto architecture = bikeofc::docs::source_text("docs/ARCHITECTURE.md");
  std::string unknown;
  std::size_t checked = 0;
  for (auto open = architecture.find('`'); open != std::string::npos;) {
    const auto close = architecture.find('`', open + 1);
    if (close == std::string::npos) break;
    const auto span = architecture.substr(open + 1, close - open - 1);
    open = architecture.find('`', close + 1);
    // Paths and globs are doc_paths_test.cpp's; a span across lines is no code.
    if (span.find_first_of("/*\n") != std::string::npos) continue;
    std::unordered_set<std::string> words;
    add_words(span, words);
    for (const auto& word : words) {
      if (!looks_like_code(word)) continue;
      ++checked;
      if (!source_words().contains(word)) unknown += " " + word + " (in `" + span + "`)\n";
    }
  }
  EXPECT_GE(checked, 100U);
  EXPECT_EQ(unknown, "") << "names in ARCHITECTURE.md that no source has";
}

}  // namespace

namespace {

/// The tests of tests/, as `Suite.Name`: gtest's TEST, TEST_F and TEST_P, and ctest's
/// add_test(NAME ...). (A parameterised test's instances carry a prefix and a suffix around
/// these; `Suite.*` names the suite.)
std::set<std::string> test_names() {
  std::set<std::string> names;
  const std::regex gtest(R"(TEST(?:_F|_P)?\(\s*(\w+),\s*(\w+)\))");
  const std::regex ctest(R"(add_test\(\s*NAME\s+(\w+)\.(\w+))");
  for (const auto& file : bikeofc::docs::source_tree().files) {
    if (!file.starts_with("tests/") || file == "tests/docs/doc_names_test.cpp") continue;
    const bool is_cmake = file.ends_with("CMakeLists.txt");
    if (!is_cmake && !file.ends_with(".cpp")) continue;
    const auto text = bikeofc::docs::source_text(file);
    const auto& pattern = is_cmake ? ctest : gtest;
    for (auto m = std::sregex_iterator(text.begin(), text.end(), pattern);
         m != std::sregex_iterator(); ++m) {
      names.insert((*m)[1].str() + "." + (*m)[2].str());
    }
  }
  return names;
}

TEST(ArchitectureFacts, EveryTestItCitesExists) {
  const auto architecture = bikeofc::docs::source_text("docs/ARCHITECTURE.md");
  const auto tests = test_names();
  ASSERT_GE(tests.size(), 100U);
  const std::regex cited(R"(`([A-Z]\w*)\.(\w+|\*)`)");
  std::size_t checked = 0;
  for (auto m = std::sregex_iterator(architecture.begin(), architecture.end(), cited);
       m != std::sregex_iterator(); ++m) {
    ++checked;
    const std::string suite = (*m)[1];
    const std::string name = (*m)[2];
    const bool found =
        name == "*"
            ? std::any_of(tests.begin(), tests.end(),
                          [&](const std::string& test) { return test.starts_with(suite + "."); })
            : tests.contains(suite + "." + name);
    EXPECT_TRUE(found) << "ARCHITECTURE.md cites the test " << suite << "." << name
                       << ", which tests/ does not have";
  }
  EXPECT_GE(checked, 5U);
}

}  // namespace
