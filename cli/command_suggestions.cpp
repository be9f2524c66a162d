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

}  // namespace

std::vector<std::string> similar_subcommands(const CLI::App& app, const std::string& typed) {
  std::vector<std::pair<std::size_t, std::string>> ranked;
  for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
    const std::string& name = command->get_name();
    const std::size_t distance = name.rfind(typed, 0) == 0 ? 0 : edit_distance(typed, name);
    if (distance <= 2) ranked.emplace_back(distance, name);
  }
  std::sort(ranked.begin(), ranked.end());
  std::vector<std::string> names;
  for (const auto& [distance, name] : ranked) names.push_back(name);
  return names;
}

std::string unknown_subcommand_message(const CLI::App& app, int argc, const char* const* argv) {
  if (argc < 2 || argv[1][0] == '-') return {};
  const std::string typed = argv[1];
  for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (command->get_name() == typed) return {};
  }
  std::string message = "bikeofc: '" + typed + "' is not a command.";
  const auto similar = similar_subcommands(app, typed);
  if (!similar.empty()) {
    message += " Did you mean";
    for (std::size_t i = 0; i < similar.size(); ++i)
      message += (i ? ", '" : " '") + similar[i] + "'";
    message += "?";
  }
  return message + "\nRun 'bikeofc --help' for the list of commands.";
}

}  // namespace bikeofc::cli
