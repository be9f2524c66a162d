#include "bikeofc/spec/computation.hpp"

#include <nlohmann/json.hpp>

#include "bikeofc/spec/experiment_spec.hpp"
#include "boundary_spec.hpp"
#include "saturating.hpp"
#include "threshold_spec.hpp"

namespace bikeofc::spec {
namespace {

template <class... Visitors>
struct Overloaded : Visitors... {
  using Visitors::operator()...;
};
// Spelled out: clang 14 (the fuzz build) does not deduce an aggregate's template arguments.
template <class... Visitors>
Overloaded(Visitors...) -> Overloaded<Visitors...>;

using detail::saturating_product;

}  // namespace

const char* kind_name(const Computation& computation) {
  // kName views a string literal, so its data() ends in a NUL.
  return std::visit([](const auto& kind) { return kind.kName.data(); }, computation);
}

const char* store_name(TrialStore store) {
  return store == TrialStore::summary ? "summary" : "trials";
}

const std::vector<std::string_view>& store_names() {
  static const std::vector<std::string_view> names = {store_name(TrialStore::trials),
                                                      store_name(TrialStore::summary)};
  return names;
}

bool stores_summaries(const Computation& computation) {
  const auto* trials = std::get_if<TrialsComputation>(&computation);
  return trials != nullptr && trials->store == TrialStore::summary;
}

const std::vector<std::string_view>& kind_names() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> list;
    for_each_kind([&]<class Kind>(std::type_identity<Kind>) { list.push_back(Kind::kName); });
    return list;
  }();
  return names;
}

std::optional<Computation> computation_of_kind(std::string_view kind,
                                               std::optional<std::int64_t> trials_per_point,
                                               std::string_view spec_json) {
  if (kind == kind_name(TrialsComputation{})) {
    if (!trials_per_point) return std::nullopt;
    TrialsComputation trials{*trials_per_point};
    // "store" is the document's (ExperimentSpec::parse checked it); absent: "trials".
    const auto document = nlohmann::json::parse(spec_json, nullptr, false);
    if (document.is_object() && document.contains("store")) {
      if (document.at("store") == store_name(TrialStore::summary)) {
        trials.store = TrialStore::summary;
      } else if (document.at("store") != store_name(TrialStore::trials)) {
        return std::nullopt;
      }
    }
    return trials;
  }
  if (trials_per_point) return std::nullopt;
  if (kind == kind_name(StabilityComputation{})) return StabilityComputation{};
  if (kind == kind_name(ThresholdComputation{})) {
    const auto document = nlohmann::json::parse(spec_json, nullptr, false);
    if (!document.is_object() || !document.contains("threshold")) return std::nullopt;
    std::vector<SpecError> errors;
    auto threshold = detail::parse_threshold(document.at("threshold"), "/threshold", errors);
    if (!threshold) return std::nullopt;
    return *threshold;
  }
  if (kind == kind_name(BoundaryComputation{})) {
    const auto document = nlohmann::json::parse(spec_json, nullptr, false);
    if (!document.is_object() || !document.contains("boundary")) return std::nullopt;
    std::vector<SpecError> errors;
    auto boundary = detail::parse_boundary(document.at("boundary"), "/boundary", errors);
    if (!boundary) return std::nullopt;
    return *boundary;
  }
  return std::nullopt;
}

std::optional<std::int64_t> trials_per_point(const Computation& computation) {
  if (const auto* trials = std::get_if<TrialsComputation>(&computation))
    return trials->trials_per_point;
  return std::nullopt;
}

std::int64_t results_total(const Computation& computation, std::int64_t points) {
  return std::visit(Overloaded{[&](const TrialsComputation& trials) {
                                 return saturating_product(points, trials.trials_per_point);
                               },
                               [&](const StabilityComputation&) { return points; },
                               [&](const ThresholdComputation& threshold) {
                                 const std::int64_t thresholds =
                                     saturating_product(points / threshold.levels,
                                                        threshold.thresholds_per_grid_point());
                                 return saturating_product(thresholds, threshold.trial_budget);
                               },
                               [&](const BoundaryComputation&) { return points; }},
                    computation);
}

const char* results_noun(const Computation& computation) {
  return std::visit(Overloaded{[](const TrialsComputation&) { return "trials"; },
                               [](const StabilityComputation&) { return "analyses"; },
                               [](const ThresholdComputation&) { return "trials"; },
                               [](const BoundaryComputation&) { return "analyses"; }},
                    computation);
}

bool analyses_points(const Computation& computation) {
  return std::holds_alternative<StabilityComputation>(computation) ||
         std::holds_alternative<BoundaryComputation>(computation);
}

}  // namespace bikeofc::spec
