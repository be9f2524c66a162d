// ARCHITECTURE.md's list of build targets against the build's. The build's targets are what
// CMake itself defined in this configuration (build_targets.txt, written by
// tests/docs/CMakeLists.txt from every directory's BUILDSYSTEM_TARGETS and each target's link
// libraries), so that targets named in a loop or by a function count. To these come the
// literal names of the add_library, add_executable and pybind11_add_module calls of every
// CMakeLists.txt, so that the targets of a directory this configuration leaves out (fuzz/
// outside -DBIKEOFC_FUZZ=ON, python/ in a sanitizer build) count too; their dependencies are
// checked where they are configured.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "doc_text.hpp"

namespace {

using bikeofc::docs::source_text;
using bikeofc::docs::source_tree;

struct Target {
  std::string type;       // CMake's TYPE: STATIC_LIBRARY, EXECUTABLE, ...
  std::string directory;  // relative to the source tree
  bool configured = false;
  std::set<std::string> links;            // LINK_LIBRARIES
  std::set<std::string> interface_links;  // INTERFACE_LINK_LIBRARIES without $<LINK_ONLY:>
};

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

std::string trimmed(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t");
  if (begin == std::string::npos) return {};
  return text.substr(begin, text.find_last_not_of(" \t") - begin + 1);
}

struct Build {
  std::map<std::string, Target> targets;
  std::set<std::string> directories;  // configured, relative to the source tree ("" the root)
  // Directories with a CMakeLists.txt that this configuration left out and that name targets
  // by a variable (bench/'s *_bench with -DBIKEOFC_BUILD_BENCH=OFF): their names are unknown.
  std::set<std::string> unread_directories;
};

Build read_build() {
  Build build;
  auto& targets = build.targets;
  std::istringstream lines(bikeofc::docs::read_text(BIKEOFC_BUILD_TARGETS_FILE));
  for (std::string line; std::getline(lines, line);) {
    if (line.starts_with("@")) {
      build.directories.insert(line.substr(1));
      continue;
    }
    const auto fields = split(line, '|');
    if (fields.size() != 5) throw std::runtime_error("build_targets.txt: " + line);
    Target target{fields[1], fields[2], true, {}, {}};
    for (const auto& link : split(fields[3], ';')) {
      if (!link.empty()) target.links.insert(link);
    }
    for (const auto& link : split(fields[4], ';')) {
      if (!link.empty()) target.interface_links.insert(link);
    }
    targets[fields[0]] = target;
  }
  // The literal names of the tree's CMakeLists.txt, for what this configuration leaves out.
  static const std::regex call(
      R"((add_library|add_executable|pybind11_add_module)\(\s*([\w.+-]+)\s+(\w*))");
  static const std::regex named_by_a_variable(R"((add_library|add_executable)\(\s*\$)");
  for (const auto& file : source_tree().files) {
    if (!(file == "CMakeLists.txt" || file.ends_with("/CMakeLists.txt")) ||
        file.starts_with("docs/")) {
      continue;
    }
    const auto text = source_text(file);
    const auto slash = file.rfind('/');
    const auto directory = slash == std::string::npos ? std::string() : file.substr(0, slash);
    for (auto m = std::sregex_iterator(text.begin(), text.end(), call); m != std::sregex_iterator();
         ++m) {
      if ((*m)[3] == "ALIAS" || targets.contains((*m)[2])) continue;
      targets[(*m)[2]] =
          Target{(*m)[1] == "add_executable" ? "EXECUTABLE" : "LIBRARY", directory, false, {}, {}};
    }
    if (!build.directories.contains(directory) && std::regex_search(text, named_by_a_variable)) {
      build.unread_directories.insert(directory);
    }
  }
  return build;
}

const Build& build() {
  static const Build read = read_build();
  return read;
}

const std::map<std::string, Target>& targets() { return build().targets; }

/// A library or executable of the product: not a custom target, not in tests/, bench/ or the
/// docs' examples.
bool is_product_target(const Target& target) {
  const auto top = target.directory.substr(0, target.directory.find('/'));
  return target.type != "UTILITY" && top != "tests" && top != "bench" && top != "docs";
}

/// One line of the list: the targets it is about and the dependencies it gives them.
struct ListedTargets {
  std::vector<std::string> names;  // or globs: `*_bench`
  std::set<std::string> public_links;
  std::set<std::string> private_links;  // after "PRIVATE"
};

std::vector<ListedTargets> listed_targets() {
  const auto text = bikeofc::docs::section(source_text("docs/ARCHITECTURE.md"),
                                           "## Build targets and their dependencies");
  const auto begin = text.find("```\n");
  const auto end = text.find("```", begin + 4);
  if (begin == std::string::npos || end == std::string::npos) return {};
  std::vector<ListedTargets> listed;
  std::istringstream lines(text.substr(begin + 4, end - begin - 4));
  for (std::string line; std::getline(lines, line);) {
    if (trimmed(line).empty()) continue;
    // Targets, two spaces or more, links; remarks out first, since one may hold a comma.
    line = std::regex_replace(line, std::regex(R"(\s*\([^)]*\))"), " ");
    const auto gap = line.find("  ");
    ListedTargets entry;
    for (const auto& name : split(line.substr(0, gap), ',')) entry.names.push_back(trimmed(name));
    if (gap != std::string::npos) {
      for (auto clause : split(line.substr(gap), ';')) {
        clause = trimmed(clause);
        const bool is_private = clause.starts_with("PRIVATE ");
        if (is_private) clause = clause.substr(8);
        for (const auto& item : split(clause, ',')) {
          const auto link = trimmed(item);
          if (!link.empty()) (is_private ? entry.private_links : entry.public_links).insert(link);
        }
      }
    }
    listed.push_back(entry);
  }
  return listed;
}

bool matches(const std::string& glob, const std::string& name) {
  if (glob.starts_with("*")) return name.ends_with(glob.substr(1));
  return glob == name;
}

std::string normalised(std::string name) {
  for (auto& c : name) c = c == '-' ? '_' : static_cast<char>(std::tolower(c));
  return name;
}

/// Whether the list's `listed` names the link `link`: a target of the build by its name, an
/// imported one by a part of it (`SQLite3` for SQLite::SQLite3, `cpp-httplib` for
/// PkgConfig::CPP_HTTPLIB).
bool names_link(const std::string& listed, const std::string& link) {
  if (targets().contains(link) || targets().contains(listed)) return listed == link;
  return normalised(link).find(normalised(listed)) != std::string::npos;
}

/// What `listed` and `links` do not share, spelled for a message.
std::string difference(const std::set<std::string>& listed, const std::set<std::string>& links) {
  std::string message;
  for (const auto& link : links) {
    if (std::none_of(listed.begin(), listed.end(),
                     [&](const std::string& name) { return names_link(name, link); })) {
      message += " unlisted " + link + ";";
    }
  }
  for (const auto& name : listed) {
    if (std::none_of(links.begin(), links.end(),
                     [&](const std::string& link) { return names_link(name, link); })) {
      message += " not linked " + name + ";";
    }
  }
  return message;
}

TEST(ArchitectureFacts, EveryTargetTheListNamesExists) {
  const auto listed = listed_targets();
  ASSERT_FALSE(listed.empty()) << "no target list in ARCHITECTURE.md";
  for (const auto& entry : listed) {
    for (const auto& name : entry.names) {
      const bool found = std::any_of(targets().begin(), targets().end(), [&](const auto& target) {
        return matches(name, target.first);
      });
      if (!found && !build().unread_directories.empty()) {
        std::cout << "cannot check " << name << ": this configuration leaves out "
                  << *build().unread_directories.begin() << "/\n";
        continue;
      }
      EXPECT_TRUE(found) << "ARCHITECTURE.md lists the target " << name
                         << ", which the build does not have";
    }
  }
}

TEST(ArchitectureFacts, EveryProductTargetIsListed) {
  const auto listed = listed_targets();
  for (const auto& [name, target] : targets()) {
    if (!is_product_target(target)) continue;
    EXPECT_TRUE(std::any_of(listed.begin(), listed.end(),
                            [&](const ListedTargets& entry) {
                              return std::find(entry.names.begin(), entry.names.end(), name) !=
                                     entry.names.end();
                            }))
        << "ARCHITECTURE.md's target list leaves out " << name << " (" << target.directory
        << "/CMakeLists.txt)";
  }
}

TEST(ArchitectureFacts, TheListedDependenciesAreTheBuilds) {
  for (const auto& entry : listed_targets()) {
    for (const auto& name : entry.names) {
      const auto found = targets().find(name);
      if (found == targets().end() || !found->second.configured) continue;
      const Target& target = found->second;
      if (target.type.ends_with("_LIBRARY") && target.type != "MODULE_LIBRARY") {
        // A library's PUBLIC links are its interface's; its PRIVATE ones the rest.
        std::set<std::string> private_links;
        std::set_difference(target.links.begin(), target.links.end(),
                            target.interface_links.begin(), target.interface_links.end(),
                            std::inserter(private_links, private_links.end()));
        EXPECT_EQ(difference(entry.public_links, target.interface_links), "")
            << name << "'s PUBLIC links";
        EXPECT_EQ(difference(entry.private_links, private_links), "") << name << "'s PRIVATE links";
      } else {
        // A program's or a module's links are its own: PUBLIC or PRIVATE makes no difference.
        std::set<std::string> all = entry.public_links;
        all.insert(entry.private_links.begin(), entry.private_links.end());
        EXPECT_EQ(difference(all, target.links), "") << name << "'s links";
      }
    }
  }
}

TEST(ArchitectureFacts, EveryBenchProgramIsDescribed) {
  const auto architecture = source_text("docs/ARCHITECTURE.md");
  for (const auto& [name, target] : targets()) {
    if (target.directory.starts_with("bench") && target.type == "EXECUTABLE") {
      EXPECT_TRUE(bikeofc::docs::names_in_backticks(architecture, name))
          << "ARCHITECTURE.md does not name the bench program " << name;
    }
  }
  for (const auto& file : source_tree().files) {
    if (file.starts_with("bench/") && file.ends_with(".sh")) {
      EXPECT_TRUE(bikeofc::docs::names_in_backticks(architecture, file.substr(file.rfind('/') + 1)))
          << "ARCHITECTURE.md does not name the bench script " << file;
    }
  }
}

}  // namespace
