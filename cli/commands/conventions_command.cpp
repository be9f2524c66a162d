// `bikeofc conventions [--format table|json]`: every modelling convention the papers leave
// open, what its choices mean and which results they decide (core::Parameter::convention).

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bikeofc/core/parameter_registry.hpp"
#include "commands.hpp"
#include "json_output.hpp"

namespace bikeofc::cli {
namespace {

std::string default_choice(const core::Parameter& parameter) {
  return std::string(parameter.get_choice(parameter.default_point()));
}

// `text` wrapped to `width` columns, each line after `indent`.
std::string wrapped(const std::string& text, std::size_t width, const std::string& indent) {
  std::istringstream words(text);
  std::string word, line, out;
  while (words >> word) {
    if (!line.empty() && indent.size() + line.size() + 1 + word.size() > width) {
      out += indent + line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) out += indent + line + "\n";
  return out;
}

void print_conventions(const std::string& format, std::ostream& out) {
  if (is_json_format(format)) {
    nlohmann::ordered_json all = nlohmann::ordered_json::array();
    for (const core::Parameter* p : core::conventions()) {
      nlohmann::ordered_json row;
      row["name"] = p->name;
      row["choices"] = p->choices;
      row["default"] = default_choice(*p);
      if (p->controller_only) row["controller_only"] = core::to_string(*p->controller_only);
      row["help"] = p->help;
      row["convention"] = p->convention;
      all.push_back(row);
    }
    if (format == output_format::jsonl) {
      for (const auto& row : all) out << row.dump() << "\n";
    } else {
      out << all.dump(2) << "\n";
    }
    return;
  }
  out << "Modelling conventions the papers leave open (MODEL.md section 6). Each is a "
         "parameter of a point,\nstored in the points table and named in every results "
         "header and figure.\n";
  for (const core::Parameter* p : core::conventions()) {
    std::string choices;
    for (std::string_view choice : p->choices)
      choices += (choices.empty() ? "" : " | ") + std::string(choice);
    out << "\n"
        << p->name << ": " << choices << " (default " << default_choice(*p)
        << (p->controller_only
                ? std::string(", controller ") + core::to_string(*p->controller_only) + " only"
                : std::string())
        << ")\n"
        << wrapped(std::string(p->help), 96, "    ")
        << wrapped(std::string(p->convention), 96, "    ");
  }
}

}  // namespace

void register_conventions_command(CLI::App& app) {
  auto format = std::make_shared<std::string>("table");
  CLI::App* command = app.add_subcommand(
      "conventions",
      "The modelling conventions the papers leave open: their choices, the reading each "
      "encodes and the results it decides");
  add_format_option(*command, *format, {"table"}, "an array, one object per convention")
      ->capture_default_str();
  command->callback([format] { print_conventions(*format, std::cout); });
}

}  // namespace bikeofc::cli
