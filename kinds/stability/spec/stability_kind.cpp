// The stability kind's spec (stability_spec.hpp): no trial count, one analysis per point.

#include <nlohmann/json.hpp>

#include "experiment_sections.hpp"

namespace bikeofc::spec {

using nlohmann::json;
using StabilitySpec = detail::SpecKind<StabilityComputation>;

std::optional<std::int64_t> StabilitySpec::read_trials(const detail::ExperimentObject& object) {
  // A stability experiment analyses each point's linearised delayed loop instead of
  // simulating it (MODEL.md section 5): one analysis per point and no trials, so "trials"
  // is left out (a 1 is accepted, as the schema allows, and means nothing more).
  if (const json* value = object.optional("trials");
      value && !(value->is_number_integer() && *value == 1)) {
    object.errors.add(
        object.at("trials"),
        "trials = " + detail::show(*value) +
            ": a stability experiment has one analysis per point (leave \"trials\" out, or 1)");
  }
  return std::nullopt;
}

std::optional<StabilityComputation> StabilitySpec::stored(
    std::optional<std::int64_t> trials_per_point, std::string_view) {
  if (trials_per_point) return std::nullopt;
  return StabilityComputation{};
}

std::optional<detail::ResultsCount> StabilitySpec::results_count(
    const detail::ExperimentObject& object, const detail::ComputationSection&,
    const std::vector<detail::Axis>& axes, std::int64_t point_count) {
  return detail::ResultsCount{
      point_count,
      std::to_string(point_count) + " points = " + std::to_string(point_count) + " analyses",
      axes.empty() ? object.at("kind") : object.at("sweep")};
}

}  // namespace bikeofc::spec
