#pragma once
// `bikeofc completion bash|zsh`: completion scripts generated from the command line itself
// (every subcommand and its visible options), so that they never fall behind it. The build
// writes both and `cmake --install` puts them where bash-completion and zsh look.

#include <CLI/CLI.hpp>
#include <string>

namespace bikeofc::cli {

/// A bash script: `complete -F _bikeofc bikeofc`, subcommands first, then each one's options,
/// the values of an option that allows a fixed set (CLI::IsMember: the registry's enums,
/// --format), experiment ids where a command takes one (from `bikeofc experiments` of the
/// --db database); files for anything else.
std::string bash_completion(const CLI::App& app);
/// A zsh script (#compdef bikeofc): subcommands with their descriptions, options with theirs
/// and their fixed sets of values.
std::string zsh_completion(const CLI::App& app);

void register_completion_command(CLI::App& app);

}  // namespace bikeofc::cli
