// The trials kind's spec (trials_spec.hpp): "trials" per point, required; "store" may be
// "summary".

#include <nlohmann/json.hpp>

#include "experiment_sections.hpp"
#include "saturating.hpp"

namespace bikeofc::spec {

using nlohmann::json;
using TrialsSpec = detail::SpecKind<TrialsComputation>;

const char* store_name(TrialStore store) {
  return store == TrialStore::summary ? "summary" : "trials";
}

const std::vector<std::string_view>& store_names() {
  static const std::vector<std::string_view> names = {store_name(TrialStore::trials),
                                                      store_name(TrialStore::summary)};
  return names;
}

/// "trials": required of a trials experiment (also when "kind" is invalid).
std::optional<std::int64_t> TrialsSpec::read_trials(const detail::ExperimentObject& object) {
  if (const json* value = object.require("trials")) {
    return read_integer_field(detail::kTrialsField, *value, object.at("trials"), object.errors);
  }
  return std::nullopt;
}

TrialsComputation TrialsSpec::computation(const detail::ComputationSection& section) {
  return TrialsComputation{*section.trials, section.store};
}

std::optional<TrialsComputation> TrialsSpec::stored(std::optional<std::int64_t> trials_per_point,
                                                    std::string_view spec_json) {
  if (!trials_per_point) return std::nullopt;
  TrialsComputation trials{*trials_per_point};
  // "store" is the document's (ExperimentSpec::parse checked it); absent: "trials".
  if (const auto store = detail::stored_object(spec_json, "store")) {
    if (*store == store_name(TrialStore::summary)) {
      trials.store = TrialStore::summary;
    } else if (*store != store_name(TrialStore::trials)) {
      return std::nullopt;
    }
  }
  return trials;
}

std::optional<detail::ResultsCount> TrialsSpec::results_count(
    const detail::ExperimentObject& object, const detail::ComputationSection& section,
    const std::vector<detail::Axis>& axes, std::int64_t point_count) {
  if (!section.trials) return std::nullopt;
  const std::int64_t total = detail::saturating_product(point_count, *section.trials);
  return detail::ResultsCount{total,
                              std::to_string(point_count) + " points x " +
                                  std::to_string(*section.trials) +
                                  " trials = " + std::to_string(total) + " trials",
                              axes.empty() ? object.at("trials") : object.at("sweep")};
}

std::int64_t TrialsSpec::results_total(const TrialsComputation& trials, std::int64_t points) {
  return detail::saturating_product(points, trials.trials_per_point);
}

}  // namespace bikeofc::spec
