#include "doc_text.hpp"

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace bikeofc::docs {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string source_text(const std::string& path) {
  return read_text(std::string(BIKEOFC_TEST_SOURCE_DIR) + "/" + path);
}

std::string section(const std::string& markdown, const std::string& heading) {
  const auto level = heading.find(' ');
  const std::string start = "\n" + heading + "\n";
  const auto begin = markdown.find(start);
  if (begin == std::string::npos) return {};
  auto end = begin + start.size();
  // The next heading of this level or a higher one: a line of at most `level` '#' and a space.
  while ((end = markdown.find("\n#", end)) != std::string::npos) {
    const auto hashes = markdown.find_first_not_of('#', end + 1) - (end + 1);
    if (hashes <= level && markdown[end + 1 + hashes] == ' ') break;
    ++end;
  }
  return markdown.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

bool names_in_backticks(const std::string& markdown, const std::string& name) {
  return markdown.find("`" + name + "`") != std::string::npos;
}

namespace {

SourceTree walk_source_tree() {
  namespace fs = std::filesystem;
  const fs::path root(BIKEOFC_TEST_SOURCE_DIR);
  SourceTree tree;
  for (auto entry = fs::recursive_directory_iterator(root);
       entry != fs::recursive_directory_iterator(); ++entry) {
    const auto relative = entry->path().lexically_relative(root).generic_string();
    if (entry->is_directory()) {
      // A build tree (build/, build-asan/, ...) holds generated files, not the repository's.
      if (entry->path().filename() == ".git" || fs::exists(entry->path() / "CMakeCache.txt")) {
        entry.disable_recursion_pending();
        continue;
      }
      tree.directories.insert(relative);
      if (entry.depth() == 0) tree.top_directories.insert(relative);
    } else {
      tree.files.insert(relative);
      tree.file_names.insert(entry->path().filename().string());
    }
  }
  return tree;
}

}  // namespace

const SourceTree& source_tree() {
  static const SourceTree tree = walk_source_tree();
  return tree;
}

std::vector<std::string> matches_in(const std::string& text, const std::string& pattern) {
  std::vector<std::string> found;
  const std::regex expression(pattern);
  for (auto match = std::sregex_iterator(text.begin(), text.end(), expression);
       match != std::sregex_iterator(); ++match) {
    found.push_back((*match)[1]);
  }
  return found;
}

}  // namespace bikeofc::docs
