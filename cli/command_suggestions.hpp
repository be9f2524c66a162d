#pragma once
// What `bikeofc rn` answers: the subcommands closest to a mistyped one.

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

}  // namespace bikeofc::cli
