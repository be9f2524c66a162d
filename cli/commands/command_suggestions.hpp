#pragma once
// What `bikeofc rn` and `bikeofc run --wokers 2` answer: the subcommands, or the options of
// the subcommand, closest to a mistyped one.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace bikeofc::cli {

/// The names of `app`'s subcommands within two edits (Levenshtein) of `typed`, or that
/// start with it, closest first.
std::vector<std::string> similar_subcommands(const CLI::App& app, const std::string& typed);

/// If argv[1] is neither an option nor a subcommand of `app`, the message that says so and
/// suggests the closest; empty otherwise.
std::string unknown_subcommand_message(const CLI::App& app, int argc, const char* const* argv);

/// The names ("--name") of `command`'s options within two edits of `typed` ("--name", without
/// any "=value"), or that start with it, closest first.
std::vector<std::string> similar_options(const CLI::App& command, const std::string& typed);

/// For each "--name" on the command line that the subcommand argv[1] does not know, a line
/// "bikeofc SUB: unknown option '--name'. Did you mean '--other'?"; empty if there is none
/// (the error was another).
std::string unknown_option_message(const CLI::App& app, int argc, const char* const* argv);

}  // namespace bikeofc::cli
