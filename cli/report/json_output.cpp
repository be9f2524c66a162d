#include "json_output.hpp"

#include <ostream>

namespace bikeofc::cli {

bool is_json_format(const std::string& format) {
  return format == output_format::json || format == output_format::jsonl;
}

CLI::Option* add_format_option(CLI::App& command, std::string& format,
                               const std::vector<std::string>& choices, const std::string& what) {
  std::vector<std::string> all = choices;
  all.insert(all.end(), {output_format::json, output_format::jsonl});
  std::string description;
  for (const auto& choice : choices) description += choice + ", ";
  description += "json (one document: " + what +
                 "), or jsonl (one object per line); pandas: read_json(f) for json, "
                 "read_json(f, lines=True) for jsonl";
  CLI::Option* option =
      command.add_option("--format", format, description)->check(CLI::IsMember(all));
  if (!choices.empty() && format.empty()) format = choices.front();
  command.add_flag_callback(
      "--json", [&format] { format = output_format::json; }, "The same as --format json");
  return option;
}

void print_json_rows(const std::vector<nlohmann::ordered_json>& rows, const std::string& format,
                     std::ostream& out) {
  if (format == output_format::jsonl) {
    for (const auto& row : rows) out << row.dump() << '\n';
    return;
  }
  nlohmann::ordered_json array = nlohmann::ordered_json::array();
  for (const auto& row : rows) array.push_back(row);
  out << array.dump() << '\n';
}

void print_json_rows(const nlohmann::json& rows, const std::string& format, std::ostream& out) {
  if (format == output_format::jsonl) {
    for (const auto& row : rows) out << row.dump() << '\n';
    return;
  }
  out << (rows.is_array() ? rows : nlohmann::json::array()).dump() << '\n';
}

void print_json_object(const nlohmann::ordered_json& object, std::ostream& out) {
  out << object.dump() << '\n';
}

}  // namespace bikeofc::cli
