#pragma once
// The one JSON of every command: `--format json` prints ONE document (an array of rows, or
// one object where a command answers with one), so that `json.load`, `jq` and
// `pandas.read_json(f)` read it whatever the number of rows; `--format jsonl` prints one
// object per line (JSON Lines: `pandas.read_json(f, lines=True)`, streaming with `jq -c`).
// `--json` is kept as the alias of `--format json`.

#include <CLI/CLI.hpp>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace bikeofc::cli {

namespace output_format {
inline constexpr const char* table = "table";
inline constexpr const char* csv = "csv";
inline constexpr const char* json = "json";
inline constexpr const char* jsonl = "jsonl";
}  // namespace output_format

/// True for json and jsonl.
bool is_json_format(const std::string& format);

/// Adds `--format` with `choices` (each command's own, e.g. table and csv) followed by json
/// and jsonl, and `--json` as the alias of `--format json`. `what` says what the JSON holds,
/// e.g. "one object per point". @returns the --format option.
CLI::Option* add_format_option(CLI::App& command, std::string& format,
                               const std::vector<std::string>& choices, const std::string& what);

/// Prints `rows` as one JSON array (json) or one object per line (jsonl).
void print_json_rows(const std::vector<nlohmann::ordered_json>& rows, const std::string& format,
                     std::ostream& out);
/// nlohmann::json rows (the same, keys in their sorted order).
void print_json_rows(const nlohmann::json& rows, const std::string& format, std::ostream& out);
/// A command's one-object answer: the same compact line in json and jsonl.
void print_json_object(const nlohmann::ordered_json& object, std::ostream& out);

}  // namespace bikeofc::cli
