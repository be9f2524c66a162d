// The computation of an experiment (experiment_sections.hpp): "kind", and the fields that
// belong to a kind: "trials" of a trials experiment, the "threshold" object of a threshold
// experiment, the "boundary" object of a boundary experiment, and "store".

#include "boundary_spec.hpp"
#include "experiment_sections.hpp"
#include "threshold_spec.hpp"

namespace bikeofc::spec::detail {
namespace {

using nlohmann::json;

/// "trials": required of a trials experiment (also when "kind" is invalid); the other kinds
/// have no trial count.
std::optional<std::int64_t> read_trials(const ExperimentObject& object,
                                        const ComputationSection& section) {
  if (section.is(StabilityComputation{})) {
    // A stability experiment analyses each point's linearised delayed loop instead of
    // simulating it (MODEL.md section 5): one analysis per point and no trials, so "trials"
    // is left out (a 1 is accepted, as the schema allows, and means nothing more).
    if (const json* value = object.optional("trials");
        value && !(value->is_number_integer() && *value == 1)) {
      object.errors.add(
          object.at("trials"),
          "trials = " + show(*value) +
              ": a stability experiment has one analysis per point (leave \"trials\" out, or 1)");
    }
  } else if (section.is(ThresholdComputation{})) {
    if (const json* value = object.optional("trials")) {
      object.errors.add(object.at("trials"),
                        "trials = " + show(*value) +
                            ": a threshold experiment places its own trials (leave "
                            "\"trials\" out; threshold.trial_budget bounds them)");
    }
  } else if (section.is(BoundaryComputation{})) {
    if (const json* value = object.optional("trials")) {
      object.errors.add(object.at("trials"),
                        "trials = " + show(*value) +
                            ": a boundary experiment analyses points, it runs no trials "
                            "(leave \"trials\" out)");
    }
  } else if (const json* value = object.require("trials")) {
    return read_integer_field(kTrialsField, *value, object.at("trials"), object.errors);
  }
  return std::nullopt;
}

/// "threshold": a threshold experiment estimates thresholds adaptively (docs/ADAPTIVE.md);
/// its object names the stimulus, which becomes the sweep's last axis.
std::optional<ThresholdComputation> read_threshold(const ExperimentObject& object,
                                                   const ComputationSection& section) {
  if (section.is(ThresholdComputation{})) {
    if (const json* value = object.require("threshold")) {
      return parse_threshold(*value, object.at("threshold"), object.errors.list());
    }
  } else if (object.optional("threshold") != nullptr && object.optional("kind") != nullptr) {
    object.errors.add(object.at("threshold"),
                      "threshold: only a \"kind\": \"threshold\" experiment has one");
  } else if (object.optional("threshold") != nullptr) {
    object.errors.add(object.at("threshold"),
                      "threshold: only a \"kind\": \"threshold\" experiment has one (add "
                      "\"kind\": \"threshold\")");
  }
  return std::nullopt;
}

/// "boundary": a boundary experiment traces a stable region's boundary (docs/ADAPTIVE.md); its
/// object names the plane's two parameters, which become the sweep's last two axes.
std::optional<BoundaryComputation> read_boundary(const ExperimentObject& object,
                                                 const ComputationSection& section) {
  if (section.is(BoundaryComputation{})) {
    if (const json* value = object.require("boundary")) {
      return parse_boundary(*value, object.at("boundary"), object.errors.list());
    }
  } else if (object.optional("boundary") != nullptr) {
    object.errors.add(object.at("boundary"),
                      "boundary: only a \"kind\": \"boundary\" experiment has one (add \"kind\": "
                      "\"boundary\")");
  }
  return std::nullopt;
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
  if (store == TrialStore::summary && !section.is(TrialsComputation{})) {
    object.errors.add(object.at("store"),
                      "store = \"summary\": only a trials experiment (\"kind\": "
                      "\"trials\") stores summaries; allowed here: \"trials\"");
  }
  return store;
}

}  // namespace

Computation ComputationSection::computation() const {
  if (is(StabilityComputation{})) return StabilityComputation{};
  if (boundary) return *boundary;
  if (threshold) return *threshold;
  return TrialsComputation{*trials, store};
}

ComputationSection read_computation(const ExperimentObject& object) {
  ComputationSection section;
  if (const json* kind = object.optional("kind")) {
    if (auto choice = read_choice(*kind, object.at("kind"), "kind", kind_names(), object.errors)) {
      section.kind = *choice;
    }
  }
  section.trials = read_trials(object, section);
  section.threshold = read_threshold(object, section);
  section.boundary = read_boundary(object, section);
  section.store = read_store(object, section);
  return section;
}

}  // namespace bikeofc::spec::detail
