// `bikeofc conventions [--format table|json]`: every modelling convention the papers leave
// open, what its choices mean and which results they decide (core::Parameter::convention);
// and the line that names an experiment's conventions (conventions.hpp).

#include "conventions.hpp"

#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bikeofc/core/parameter_registry.hpp"
#include "commands.hpp"
#include "json_output.hpp"

namespace bikeofc::cli {
namespace {

std::string value_of(const core::Parameter& parameter, const core::PointSpec& point) {
  return std::string(parameter.get_choice(point));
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
      row["default"] = value_of(*p, p->default_point());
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
        << p->name << ": " << choices << " (default " << value_of(*p, p->default_point())
        << (p->controller_only
                ? std::string(", controller ") + core::to_string(*p->controller_only) + " only"
                : std::string())
        << ")\n"
        << wrapped(std::string(p->help), 96, "    ")
        << wrapped(std::string(p->convention), 96, "    ");
  }
}

}  // namespace

std::string conventions_line(const spec::ExperimentSpec& experiment) {
  if (experiment.point_count() == 0) return "conventions: (no points)";
  const core::PointSpec first = experiment.point(0).point;
  std::string line;
  for (const core::Parameter* p : core::conventions()) {
    const bool swept =
        std::find(experiment.axes.begin(), experiment.axes.end(), p->name) != experiment.axes.end();
    if (!swept && !p->applies_to(first)) continue;
    line += (line.empty() ? "" : ", ") + std::string(p->name) + " " +
            (swept ? std::string("swept") : value_of(*p, first));
  }
  return "conventions: " + line;
}

std::string conventions_line(const storage::ExperimentRow& experiment) {
  return conventions_line(spec::parse_experiment(nlohmann::json::parse(experiment.spec_json)));
}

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
