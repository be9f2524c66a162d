// The registry's top-level fields of an experiment (experiment_sections.hpp): the model and
// how each trial is integrated, the same for all its points.

#include <cmath>
#include <set>

#include "experiment_sections.hpp"

namespace bikeofc::spec::detail {
namespace {

using nlohmann::json;

/// A trial lasts at least one control interval (2 dt) and at most the limit's.
void check_intervals_per_trial(const ExperimentObject& object, const SpecLimits& limits,
                               const core::PointSpec& base) {
  const double duration = base.trial.duration;
  const double dt = base.trial.dt;
  const double intervals = duration / (2.0 * dt);
  if (intervals < 1.0) {
    object.errors.add(
        object.at("duration"),
        "duration = " + show(json(duration)) +
            ": must be at least one control interval (2 dt = " + show(json(2.0 * dt)) + ")");
  } else if (intervals > static_cast<double>(limits.max_intervals_per_trial)) {
    object.errors.add(
        object.at("dt"),
        "duration / (2 dt) = " + show(json(std::floor(intervals))) +
            " control intervals per trial: more than the limit "
            "max_intervals_per_trial = " +
            std::to_string(limits.max_intervals_per_trial) + "; dt must be >= " +
            show(json(duration / (2.0 * static_cast<double>(limits.max_intervals_per_trial)))) +
            " for duration = " + show(json(duration)));
  }
}

}  // namespace

void read_trial_fields(const ExperimentObject& object, const SpecLimits& limits,
                       core::PointSpec& base) {
  std::set<std::string_view> bad_fields;
  for (const Parameter& parameter : core::parameters()) {
    if (parameter.sweepable) continue;
    const json* value =
        parameter.name == "model" ? object.require("model") : object.optional(parameter.name);
    if (value == nullptr) continue;
    if (check_parameter_value(parameter, *value, object.at(parameter.name), object.errors)) {
      apply_parameter_value(parameter, *value, base);
    } else {
      bad_fields.insert(parameter.name);
    }
  }
  if (!bad_fields.contains("duration") && !bad_fields.contains("dt")) {
    check_intervals_per_trial(object, limits, base);
  }
}

}  // namespace bikeofc::spec::detail
