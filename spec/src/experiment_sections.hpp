#pragma once
// The sections of one experiment object, each read by its own function (experiment_spec.cpp's
// parse_one calls them in this order, which is the order of their errors):
//
//   top-level keys and "name"                 top_level_fields.cpp
//   the registry's trial fields (model, dt)   trial_fields.cpp
//   "kind", "trials", each kind's own         computation_section.cpp
//   object ("threshold", "boundary"), "store"
//   "seed", "job_size", "description",        top_level_fields.cpp
//   "combine"
//   "parameters"                              point_parameters.cpp
//   "sweep" and the sweep's size              sweep_axes.cpp
//   the axes a kind adds (threshold, boundary) kind_axes.cpp
//   results and planning limits               result_limits.cpp
//   the controller's parameters               point_parameters.cpp
//   every point by core's rules               point_validation.cpp

#include <array>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bikeofc/core/point_spec.hpp"
#include "bikeofc/spec/computation.hpp"
#include "bikeofc/spec/experiment_spec.hpp"
#include "bikeofc/spec/planning_cost.hpp"
#include "field_checks.hpp"
#include "parameters.hpp"
#include "sweep_expansion.hpp"

namespace bikeofc::spec::detail {

/// "$schema": the JSON Schema an editor validates the file against
/// (schemas/experiment.schema.json). Accepted where a document starts (an experiment, a file of
/// experiments) and ignored: not part of the stored spec or its hash.
inline constexpr std::string_view kSchemaKey = "$schema";
void check_schema_reference(const nlohmann::json& value, const std::string& pointer,
                            Errors& errors);

/// An integer top-level field and its range: what its reading checks (read_integer_field), and
/// the rule that field_rule_at names.
struct IntegerField {
  std::string_view name;
  std::int64_t low, high;
};
inline constexpr IntegerField kTrialsField{"trials", 1, 100'000};  // per point
inline constexpr IntegerField kSeedField{"seed", 0, std::numeric_limits<std::int64_t>::max()};
inline constexpr IntegerField kJobSizeField{"job_size", 1, 100'000};
inline constexpr std::array kIntegerFields{kTrialsField, kSeedField, kJobSizeField};

std::optional<std::int64_t> read_integer_field(const IntegerField& field,
                                               const nlohmann::json& value,
                                               const std::string& pointer, Errors& errors);

/// Whether `document` has a "parameters" object that sets `name`.
bool sets_parameter(const nlohmann::json& document, std::string_view name);

/// One experiment's object at `prefix` of the submitted document, and the errors found so far.
struct ExperimentObject {
  const nlohmann::json& document;
  const std::string& prefix;
  Errors& errors;

  /// The pointer of the field `key`.
  std::string at(std::string_view key) const { return pointer_child(prefix, key); }
  /// The field `key`, or nullptr (an error: it is required).
  const nlohmann::json* require(std::string_view key) const;
  /// The field `key`, or nullptr.
  const nlohmann::json* optional(std::string_view key) const;
  bool sets_parameter(std::string_view name) const {
    return detail::sets_parameter(document, name);
  }
};

/// Refuses the keys that are not top-level fields (top_level_fields()); checks "$schema".
void check_top_level_keys(const ExperimentObject& object);
/// "name" (required): empty if it is invalid.
std::string read_name(const ExperimentObject& object);

/// The registry's top-level fields (model, duration, dt, integrator, substeps, rtol, atol),
/// applied to `base`, and that a trial's duration is a number of control intervals within
/// the limits.
void read_trial_fields(const ExperimentObject& object, const SpecLimits& limits,
                       core::PointSpec& base);

/// "kind" and the fields that depend on it: "trials", each kind's own section object
/// (SpecKind<K>::kFields: "threshold", "boundary"), "store". Each kind reads its part
/// (kinds/<kind>/spec/, bikeofc/spec/spec_kind.hpp).
struct ComputationSection {
  // The default kind, the list's first (a Computation{} holds it), also when "kind" is invalid.
  std::string kind = kind_name(Computation{});
  std::optional<std::int64_t> trials;  // per point; a trials experiment only
  /// The kind's own section object (a threshold's, a boundary's), when it is read and valid.
  std::optional<Computation> object;
  TrialStore store = TrialStore::trials;

  bool is(std::string_view name) const { return kind == name; }
  bool is(const Computation& computation) const { return kind == kind_name(computation); }
  /// The computation, for a section that was read without error.
  Computation computation() const;
};
ComputationSection read_computation(const ExperimentObject& object);

/// Calls visit(std::type_identity<K>{}) for the kind K named `kind`; nothing for a name that
/// is not a kind's.
template <class Visitor>
void visit_kind_named(std::string_view kind, Visitor&& visit) {
  for_each_kind([&]<class Kind>(std::type_identity<Kind> type) {
    if (Kind::kName == kind) visit(type);
  });
}

/// The object `key` of the stored experiment `spec_json`; std::nullopt if it has none.
std::optional<nlohmann::json> stored_object(std::string_view spec_json, std::string_view key);

/// "seed", "job_size", "description" and "combine": how the experiment runs.
struct RunFields {
  std::uint64_t seed = 1;
  std::int64_t job_size = 0;  // 0: the coordinator chooses
  bool zip = false;           // "combine": "zip"; otherwise a grid
};
RunFields read_run_fields(const ExperimentObject& object);

/// "parameters": the valid values given, by core::parameters() index (nullptr: not given).
std::vector<const nlohmann::json*> read_base_parameters(const ExperimentObject& object);

/// "sweep": its axes, in expansion order; std::nullopt if any is invalid.
std::optional<std::vector<Axis>> read_sweep(const ExperimentObject& object,
                                            const SpecLimits& limits);

/// Appends the axes that the kind adds (SpecKind<K>::add_axes: a threshold's stimulus axis, a
/// boundary's two plane axes) to `axes`; false (with the errors) if they clash with the other
/// axes or parameters.
bool add_kind_axes(const ExperimentObject& object, const ComputationSection& computation, bool zip,
                   std::vector<Axis>& axes);
/// Whether `parameter` is one of `axes`.
bool is_axis(const Parameter* parameter, const std::vector<Axis>& axes);

/// The number of points of the sweep; std::nullopt (with the error) if the axes cannot be
/// zipped or the points are more than the limit.
std::optional<std::int64_t> sweep_point_count(const ExperimentObject& object,
                                              const std::vector<Axis>& axes, bool zip,
                                              const SpecLimits& limits);

/// The results an experiment stores (SpecKind<K>::results_count): `total`, said as `what`
/// ("... trials", "... analyses") at `pointer` when it is over max_results_per_experiment.
struct ResultsCount {
  std::int64_t total = 0;
  std::string what;
  std::string pointer;
};
/// Where an adaptive kind's planning cost is refused, and what it plans ("its points").
struct PlanningLimitsAt {
  std::string pointer;
  std::string what;
};

/// The experiment's results, and the planning of an adaptive kind's rounds, within the limits.
void check_result_limits(const ExperimentObject& object, const ComputationSection& computation,
                         const std::vector<Axis>& axes, std::int64_t point_count,
                         const SpecLimits& limits);

/// A parameter of one controller is refused where a point has the other controller.
void check_controller_parameters(const ExperimentObject& object, const core::PointSpec& base,
                                 const std::vector<const nlohmann::json*>& base_values,
                                 const std::vector<Axis>& axes);

/// Checks the expanded points by core's rules (core::validate), adding each different error
/// at its pointer.
void check_points(const ExperimentObject& object, const SweepExpansion& expansion);

}  // namespace bikeofc::spec::detail
