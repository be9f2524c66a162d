#include "command_suggestions.hpp"

#include <algorithm>
#include <numeric>

namespace bikeofc::cli {
namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = diagonal + (a[i - 1] != b[j - 1]);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
    }
  }
  return row[b.size()];
}

/// `names` within two edits of `typed`, or starting with it, closest first.
std::vector<std::string> closest(const std::vector<std::string>& names, const std::string& typed) {
  std::vector<std::pair<std::size_t, std::string>> ranked;
  for (const std::string& name : names) {
    const std::size_t distance = name.rfind(typed, 0) == 0 ? 0 : edit_distance(typed, name);
    if (distance <= 2) ranked.emplace_back(distance, name);
  }
  std::sort(ranked.begin(), ranked.end());
  std::vector<std::string> sorted;
  for (const auto& [distance, name] : ranked) sorted.push_back(name);
  return sorted;
}

std::string did_you_mean(const std::vector<std::string>& similar) {
  if (similar.empty()) return {};
  std::string text = " Did you mean";
  for (std::size_t i = 0; i < similar.size() && i < 3; ++i)
    text += (i ? ", '" : " '") + similar[i] + "'";
  return text + "?";
}

}  // namespace

void add_option_names(const CLI::App& command, std::vector<std::string>& names) {
  for (const CLI::Option* option : command.get_options()) {
    for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
  }
  // Option groups are unnamed subcommands of their own.
  for (const CLI::App* group :
       command.get_subcommands([](const CLI::App* sub) { return sub->get_name().empty(); }))
    add_option_names(*group, names);
}

std::vector<std::string> similar_options(const CLI::App& command, const std::string& typed) {
  std::vector<std::string> names;
  add_option_names(command, names);
  return closest(names, typed);
}

std::string unknown_option_message(const CLI::App& app, int argc, const char* const* argv) {
  if (argc < 2 || argv[1][0] == '-') return {};
  const CLI::App* command = nullptr;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (sub->get_name() == argv[1]) command = sub;
  }
  if (command == nullptr) return {};
  std::string message;
  for (int i = 2; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--") break;
    if (word.rfind("--", 0) != 0 || word.size() < 3) continue;
    const std::string name = word.substr(0, word.find('='));
    if (command->get_option_no_throw(name) != nullptr) continue;
    message += (message.empty() ? "" : "\n") + std::string("bikeofc ") + argv[1] +
               ": unknown option '" + name + "'." + did_you_mean(similar_options(*command, name));
  }
  if (message.empty()) return {};
  return message + "\nRun 'bikeofc " + argv[1] + " --help' for its options.";
}

std::vector<std::string> similar_subcommands(const CLI::App& app, const std::string& typed) {
  std::vector<std::string> names;
  for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; }))
    names.push_back(command->get_name());
  return closest(names, typed);
}

std::string unknown_subcommand_message(const CLI::App& app, int argc, const char* const* argv) {
  if (argc < 2 || argv[1][0] == '-') return {};
  const std::string typed = argv[1];
  for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (command->get_name() == typed) return {};
  }
  std::string message = "bikeofc: '" + typed + "' is not a command.";
  message += did_you_mean(similar_subcommands(app, typed));
  return message + "\nRun 'bikeofc --help' for the list of commands.";
}

}  // namespace bikeofc::cli
