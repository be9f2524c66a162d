// The line that names an experiment's conventions (conventions.hpp); `bikeofc conventions`
// lists them all (commands/conventions_command.cpp).

#include "conventions.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "bikeofc/core/parameter_registry.hpp"

namespace bikeofc::cli {

std::string conventions_line(const spec::ExperimentSpec& experiment) {
  if (experiment.point_count() == 0) return "conventions: (no points)";
  const core::PointSpec first = experiment.point(0).point;
  std::string line;
  for (const core::Parameter* p : core::conventions()) {
    const bool swept =
        std::find(experiment.axes.begin(), experiment.axes.end(), p->name) != experiment.axes.end();
    if (!swept && !p->applies_to(first)) continue;
    line += (line.empty() ? "" : ", ") + std::string(p->name) + " " +
            (swept ? std::string("swept") : std::string(p->get_choice(first)));
  }
  return "conventions: " + line;
}

std::string conventions_line(const storage::ExperimentRow& experiment) {
  return conventions_line(spec::parse_experiment(nlohmann::json::parse(experiment.spec_json)));
}

}  // namespace bikeofc::cli
