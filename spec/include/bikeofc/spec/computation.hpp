#pragma once
// What an experiment computes at each sweep point: closed-loop trials, or the linear stability
// analysis of the point's delayed closed loop (core::point_stability; "kind": "stability").
// An analysis is not a trial: a stability experiment has no trial count, and its progress
// counts points analysed.

#include <cstdint>
#include <optional>
#include <string_view>
#include <variant>

namespace bikeofc::spec {

/// trials_per_point closed-loop trials of each point (trial noise = f(seed, point, trial)).
struct TrialsComputation {
  std::int64_t trials_per_point = 0;
  bool operator==(const TrialsComputation&) const = default;
};

/// One linear stability analysis of each point.
struct StabilityComputation {
  bool operator==(const StabilityComputation&) const = default;
};

using Computation = std::variant<TrialsComputation, StabilityComputation>;

/// The kind as specs ("kind") and the store (experiments.kind) spell it: "trials", "stability".
const char* kind_name(const Computation& computation);
/// The computation of kind `kind` (kind_name's inverse); a trials computation takes
/// trials_per_point, a stability one none. std::nullopt for an unknown kind, or a trial count
/// given (or missing) where the kind has none (needs one).
std::optional<Computation> computation_of_kind(std::string_view kind,
                                               std::optional<std::int64_t> trials_per_point);
/// The trial count of a trials computation; std::nullopt for a stability one.
std::optional<std::int64_t> trials_per_point(const Computation& computation);
/// Results stored per point: its trials, or its one analysis.
std::int64_t results_per_point(const Computation& computation);
/// What the results are called in progress output: "trials" or "analyses".
const char* results_noun(const Computation& computation);

}  // namespace bikeofc::spec
