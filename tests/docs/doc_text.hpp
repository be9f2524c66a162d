#pragma once
// What the docs tests read: the text of the docs and the files of the source tree, which is
// walked once (the build trees inside it and .git left out).

#include <set>
#include <string>
#include <vector>

namespace bikeofc::docs {

std::string read_text(const std::string& path);

/// The text of `path` relative to the source tree.
std::string source_text(const std::string& path);

/// The part of `markdown` from the heading `heading` (e.g. "## Storage") to the next heading of
/// the same or a higher level; empty if there is none.
std::string section(const std::string& markdown, const std::string& heading);

/// Whether `markdown` has `name` in backticks, alone: `name`.
bool names_in_backticks(const std::string& markdown, const std::string& name);

/// The source tree's files and directories, as paths relative to its root.
struct SourceTree {
  std::set<std::string> files;
  std::set<std::string> directories;
  std::set<std::string> file_names;       // the files' last components
  std::set<std::string> top_directories;  // the root's directories (core, docs, .ci, ...)
};
const SourceTree& source_tree();

/// The first group of every match of the ECMAScript `pattern` in `text`.
std::vector<std::string> matches_in(const std::string& text, const std::string& pattern);

}  // namespace bikeofc::docs
