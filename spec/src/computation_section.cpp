// The computation of an experiment (experiment_sections.hpp): "kind", and the fields that
// depend on it: "trials", each kind's own section object, and "store". What each kind says
// about them is its SpecKind's (kinds/<kind>/spec/).

#include "experiment_sections.hpp"

namespace bikeofc::spec::detail {
namespace {

using nlohmann::json;

/// Whether an experiment of kind `kind` may store summaries.
bool stores_summaries(std::string_view kind) {
  bool summaries = false;
  visit_kind_named(kind, [&]<class Kind>(std::type_identity<Kind>) {
    summaries = SpecKind<Kind>::kStoresSummaries;
  });
  return summaries;
}

/// "store": "summary" keeps per point each block of 64 trials as sufficient statistics
/// (core/trial_summary.hpp) instead of a row per trial: for trials experiments only (a
/// threshold's rounds are planned from its trials' rows, the others store analyses).
TrialStore read_store(const ExperimentObject& object, const ComputationSection& section) {
  const json* value = object.optional("store");
  if (value == nullptr) return TrialStore::trials;
  const auto choice =
      read_choice(*value, object.at("store"), "store", store_names(), object.errors);
  if (!choice) return TrialStore::trials;
  const TrialStore store =
      *choice == store_name(TrialStore::summary) ? TrialStore::summary : TrialStore::trials;
  if (store == TrialStore::summary && !stores_summaries(section.kind)) {
    object.errors.add(object.at("store"),
                      "store = \"summary\": only a trials experiment (\"kind\": "
                      "\"trials\") stores summaries; allowed here: \"trials\"");
  }
  return store;
}

}  // namespace

Computation ComputationSection::computation() const {
  std::optional<Computation> computation;
  visit_kind_named(kind, [&]<class Kind>(std::type_identity<Kind>) {
    computation = SpecKind<Kind>::computation(*this);
  });
  return *computation;
}

ComputationSection read_computation(const ExperimentObject& object) {
  ComputationSection section;
  if (const json* kind = object.optional("kind")) {
    if (auto choice = read_choice(*kind, object.at("kind"), "kind", kind_names(), object.errors)) {
      section.kind = *choice;
    }
  }
  visit_kind_named(section.kind, [&]<class Kind>(std::type_identity<Kind>) {
    section.trials = SpecKind<Kind>::read_trials(object);
  });
  // Each kind reads its own object, or refuses it in an experiment of another kind.
  for_each_kind(
      [&]<class Kind>(std::type_identity<Kind>) { SpecKind<Kind>::read_section(object, section); });
  section.store = read_store(object, section);
  return section;
}

std::optional<json> stored_object(std::string_view spec_json, std::string_view key) {
  const auto document = json::parse(spec_json, nullptr, false);
  if (!document.is_object() || !document.contains(key)) return std::nullopt;
  return document.at(std::string(key));
}

}  // namespace bikeofc::spec::detail
