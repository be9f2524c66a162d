#pragma once
// The spec layer's kind template (docs/KINDS.md, "The spec layer"): what a kind's spec says
// and stores, specialised by each kind's entry header kinds/<kind>/spec/<kind>_spec.hpp and
// defined in that folder's .cpp files. The generic code (spec/src) dispatches on a
// Computation with std::visit, on a kind's name with detail::visit_kind_named, and over all
// kinds with for_each_kind; it never names a kind.
//
// Each specialisation SpecKind<K> provides:
//   kFields                  its own top-level fields (its section object), listed after "kind"
//   kResultsNoun             what its results are called: "trials" or "analyses"
//   kAnalysesPoints          whether each result is a point's stability analysis
//   kStoresSummaries         whether it may "store": "summary" (then K has a `store`)
//   read_trials(object)      "trials" in an experiment of this kind: its count, or its error
//   read_section(object, s)  its section object: read when it is the kind, refused otherwise
//   computation(section)     the computation of a section read without error
//   stored(trials, json)     the computation as the store keeps it (computation_of_kind)
//   results_count(...)       the results it stores, for max_results_per_experiment
//   results_total(k, points), trials_per_point(k)
//   kSchemaDescription       its part of "kind"'s description in the schema
//   kHasTrialCount           whether "trials" is required (the schema's condition)
// and, where the kind has them (an adaptive kind):
//   add_axes(object, k, zip, axes)       the axes it adds to the sweep
//   planning_cost(k, points)             what planning its rounds costs (planning_cost.hpp)
//   planning_limits_at(object)           where and how that cost is refused
//   object_schema()                      the JSON Schema of its section object

#include <nlohmann/json_fwd.hpp>

namespace bikeofc::spec {

struct SpecLimits;
struct PlanningCost;

namespace detail {

struct ExperimentObject;
struct ComputationSection;
struct Axis;
struct ResultsCount;
struct PlanningLimitsAt;

/// Specialised by each kind (kinds/<kind>/spec/<kind>_spec.hpp); a kind without one does not
/// compile: SpecKind<...> is incomplete.
template <class Computation>
struct SpecKind;

}  // namespace detail
}  // namespace bikeofc::spec
